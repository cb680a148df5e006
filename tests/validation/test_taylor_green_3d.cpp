// Brachet's 3D Taylor–Green vortex (issue 27): the scene's rules, the start every solver takes
// (energy and enstrophy, exact or of the discrete operator), the spectral solver in 3D, and the
// dissipation metrics against the DNS, fed the DNS itself and broken records.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/analytic/taylor_green.h"
#include "core/errors.h"
#include "core/metric_names.h"
#include "core/run.h"
#include "core/scales.h"
#include "validation/dissipation.h"
#include "validation/reference_data.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"
#include "validation/spectrum.h"

namespace parallax {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::string box_text(int dim, const std::string& z_sides = "back: periodic, front: periodic") {
  const std::string l = "6.283185307179586";
  if (dim == 2) {
    return "domain: {box: [[0, 0], [" + l + ", " + l +
           "]], left: periodic, right: periodic, bottom: periodic, top: periodic}\n";
  }
  return "domain: {box: [[0, 0, 0], [" + l + ", " + l + ", " + l +
         "]], left: periodic, right: periodic, bottom: periodic, top: periodic, " + z_sides + "}\n";
}

Scene tgv(int cells, const std::string& fluid = "{density: 1.0, viscosity: 6.25e-4}",
          double end = 1.0) {
  const std::string n = std::to_string(cells);
  const std::string level = "{cells: [" + n + ", " + n + ", " + n + "]}";
  const std::string text =
      "name: tgv\nfluid: " + fluid + "\n" + box_text(3) +
      "initial: {taylor_green_3d: {velocity: 1.0}}\ntime: {end: " + std::to_string(end) +
      ", cfl: 0.5}\nsolvers: {spectral: {levels: [" + level + "]}, eulerian: {levels: [" + level +
      "], pressure_solver: fft}}\n";
  return parse_scene(text, "tgv.yaml", {}, solver_schemas());
}

double volume(const Scene& s) {
  return s.domain.length(0) * s.domain.length(1) * s.domain.length(2);
}

void run_to(Solver& s, double end) {
  while (s.time() < end - 1e-14) s.advance(std::min(s.stable_dt(), end - s.time()));
}

TEST(TaylorGreen3D, SceneNeedsAPeriodicThreeDimensionalBox) {
  const std::string init = "initial: {taylor_green_3d: {velocity: 1.0}}\ntime: {end: 1}\n";
  try {
    parse_scene("name: a\nfluid: {density: 1.0}\n" + box_text(2) + init, "a.yaml", {},
                solver_schemas());
    FAIL() << "a 2D box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3D box"), std::string::npos) << e.what();
  }
  try {
    parse_scene("name: b\nfluid: {density: 1.0}\n" + box_text(3, "back: wall, front: wall") + init,
                "b.yaml", {}, solver_schemas());
    FAIL() << "walls along z were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("periodic along z"), std::string::npos) << e.what();
  }
  // Brachet's scales: U = 1, L = 1 / k = 1, so Re = U L / nu = 1600.
  const Scene s = tgv(16);
  EXPECT_NEAR(velocity_scale(s) * length_scale(s) / *s.fluid.viscosity, 1600.0, 1e-9);
}

TEST(TaylorGreen3D, FieldIsBrachetsWithItsPressure) {
  const Scene s = tgv(16);
  const auto& st = std::get<TaylorGreen3DState>(s.initial);
  const Vec x(0.3, 1.1, 2.5);
  const Vec u = taylor_green_3d_velocity(st, s.domain, x);
  EXPECT_NEAR(u[0], std::sin(0.3) * std::cos(1.1) * std::cos(2.5), 1e-15);
  EXPECT_NEAR(u[1], -std::cos(0.3) * std::sin(1.1) * std::cos(2.5), 1e-15);
  EXPECT_EQ(u[2], 0.0);
  // -grad p balances the steady part of u . grad u: at t = 0, grad p = -(u . grad) u + the part
  // that starts the flow's change, which is divergence-free. Check the pressure Poisson equation
  // lap p = -div(u . grad u) = -(d_i u_j)(d_j u_i) by centred differences.
  auto p = [&](const Vec& y) { return taylor_green_3d_pressure(st, s.domain, 1.0, y); };
  auto vel = [&](const Vec& y) { return taylor_green_3d_velocity(st, s.domain, y); };
  const double h = 1e-3;
  double lap = 0.0, source = 0.0;
  Eigen::Matrix3d grad;
  for (int a = 0; a < 3; ++a) {
    Vec e = Vec::Zero();
    e[a] = h;
    lap += (p(x + e) - 2.0 * p(x) + p(x - e)) / (h * h);
    grad.col(a) = (vel(x + e) - vel(x - e)) / (2.0 * h);  // grad(i, a) = d_a u_i
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) source -= grad(j, i) * grad(i, j);
  }
  EXPECT_NEAR(lap, source, 1e-5);
}

TEST(TaylorGreen3D, SpectralStartHoldsTheExactEnergyAndEnstrophy) {
  const Scene s = tgv(16);
  auto solver = make_solver("spectral");
  solver->start(s, s.level("spectral", 0));
  EXPECT_NEAR(solver->diagnostics().kinetic_energy / volume(s), 0.125, 1e-15);
  EXPECT_NEAR(solver->metrics().at("enstrophy"), 0.375, 1e-14);
  // Spectral interpolation reproduces the field between the collocation points.
  const std::vector<Vec> points = {Vec(0.1, 0.2, 0.3), Vec(3.0, 5.9, 1.7), Vec(6.2, 0.0, 4.4)};
  std::vector<Vec> u(points.size());
  solver->sample_velocity(points, u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec e =
        taylor_green_3d_velocity(std::get<TaylorGreen3DState>(s.initial), s.domain, points[i]);
    EXPECT_LT((u[i] - e).norm(), 1e-13) << i;
  }
}

TEST(TaylorGreen3D, SpectralBudgetClosesAndInviscidEnergyIsKept) {
  // Viscous: dE/dt = -2 nu Z over one step (the dealiased Galerkin convection does no work).
  const Scene s = tgv(24);
  auto solver = make_solver("spectral");
  solver->start(s, s.level("spectral", 0));
  run_to(*solver, 2.0);  // past the start, where the cascade has filled the modes
  const double dt = 0.25 * solver->stable_dt();
  const double e0 = solver->diagnostics().kinetic_energy / volume(s);
  const double z0 = solver->metrics().at("enstrophy");
  solver->advance(dt);
  const double e1 = solver->diagnostics().kinetic_energy / volume(s);
  const double z1 = solver->metrics().at("enstrophy");
  EXPECT_NEAR(-(e1 - e0) / dt / (6.25e-4 * (z0 + z1)), 1.0, 1e-4);
  // Inviscid: the energy is kept to the time scheme's error, which falls as dt^5 per unit time
  // at least (fourth order): halving the step divides the drift by more than 16.
  const Scene inviscid = tgv(24, "{density: 1.0}");
  std::vector<double> drift;
  for (double cfl : {0.4, 0.2}) {
    auto r = make_solver("spectral");
    r->start(inviscid, inviscid.level("spectral", 0));
    const double dt_fixed = cfl * r->stable_dt() / 0.5;
    const double start = r->diagnostics().kinetic_energy;
    while (r->time() < 2.0 - 1e-12) r->advance(std::min(dt_fixed, 2.0 - r->time()));
    drift.push_back(std::abs(r->diagnostics().kinetic_energy / start - 1.0));
  }
  EXPECT_LT(drift[0], 1e-6);
  EXPECT_GT(drift[0] / drift[1], 16.0) << drift[0] << " " << drift[1];
}

TEST(TaylorGreen3D, EulerianStartHoldsTheDiscreteEnergyAndEnstrophy) {
  // Face values of the field: E is exact on the uniform periodic grid (sums of sin^2), the MAC
  // curl on the edges is the exact vorticity times sin(h/2) / (h/2), so Z = 3/8 of that squared;
  // and the field is discretely divergence-free as sampled.
  const int n = 16;
  const Scene s = tgv(n);
  auto solver = make_solver("eulerian");
  solver->start(s, s.level("eulerian", 0));
  const double h = two_pi / n, f = std::sin(0.5 * h) / (0.5 * h);
  EXPECT_NEAR(solver->diagnostics().kinetic_energy / volume(s), 0.125, 1e-14);
  EXPECT_NEAR(solver->metrics().at("enstrophy"), 0.375 * f * f, 1e-13);
  EXPECT_LT(solver->metrics().at("divergence_max"), 1e-13);
}

TEST(TaylorGreen3D, LaminarStartConvergesToTheDns) {
  // At t = 1 the flow is still a few modes. The spectral solver at 32^3 holds the DNS's energy
  // and enstrophy to 1e-5 and 1e-4; the Eulerian one converges to them at second order (measured
  // enstrophy errors 0.90 % at 32^3 and 0.23 % at 64^3, energy 8.6e-5 and 2.2e-5).
  const Table dns = read_table(reference_dir() / "tgv_re1600_spectral512.csv");
  const auto t = dns.column("t"), e = dns.column("energy"), z = dns.column("enstrophy");
  const std::size_t at = 100;
  ASSERT_NEAR(t[at], 1.0, 1e-12);
  auto errors = [&](const std::string& name, int cells) {
    const Scene s = tgv(cells, "{density: 1.0, viscosity: 6.25e-4}", 1.0);
    auto solver = make_solver(name);
    solver->start(s, s.level(name, 0));
    run_to(*solver, 1.0);
    const double energy = solver->diagnostics().kinetic_energy / volume(s);
    return std::array<double, 2>{std::abs(energy / e[at] - 1.0),
                                 std::abs(solver->metrics().at("enstrophy") / z[at] - 1.0)};
  };
  const auto spectral = errors("spectral", 32);
  EXPECT_LT(spectral[0], 1e-5);
  EXPECT_LT(spectral[1], 1e-4);
  const auto coarse = errors("eulerian", 32), fine = errors("eulerian", 64);
  for (int q = 0; q < 2; ++q) {
    EXPECT_GT(std::log2(coarse[q] / fine[q]), 1.9) << q << ": " << coarse[q] << " " << fine[q];
  }
}

// A monitor.csv of the DNS itself, sampled every `every` rows up to `end`, with E times the box
// volume as a run records it; `spoil` changes one row's energy.
MonitorLog dns_record(const std::string& name, int every, double end, double spoil_at = -1.0) {
  const Table dns = read_table(reference_dir() / "tgv_re1600_spectral512.csv");
  const auto t = dns.column("t"), e = dns.column("energy"), z = dns.column("enstrophy");
  const auto dir = std::filesystem::temp_directory_path() / "parallax-test-tgv3d";
  std::filesystem::create_directories(dir);
  const auto csv = dir / (name + ".csv");
  {
    std::ofstream out(csv);
    out << "t,step,dt,kinetic_energy,enstrophy\n";
    out.precision(17);
    for (std::size_t i = 0; i < t.size() && t[i] <= end + 1e-12; i += every) {
      const double energy = std::abs(t[i] - spoil_at) < 1e-9 ? NAN : e[i] * std::pow(two_pi, 3);
      out << t[i] << "," << i << ",0.01," << energy << "," << z[i] << "\n";
    }
  }
  return MonitorLog(csv, true, 1e300);
}

TEST(TaylorGreen3D, DnsAgainstItselfScoresNearZero) {
  const Scene s = tgv(16);
  Metrics m;
  taylor_green_3d_dissipation(s, dns_record("dns", 5, 20.0), m);
  // The table's own peak, 0.01285753 at t = 8.97 (its header), from samples every 0.05.
  EXPECT_NEAR(m.at("dissipation_peak"), 0.01285753, 2e-5);
  EXPECT_NEAR(m.at("dissipation_peak_time"), 8.97, 0.02);
  EXPECT_LT(m.at("dissipation_peak_error"), 2e-3);
  EXPECT_LT(m.at("dissipation_peak_time_error"), 0.02);
  EXPECT_LT(m.at("dissipation_error_max"), 5e-3);
  EXPECT_LT(m.at("energy_error_max"), 1e-14);
  EXPECT_LT(m.at("enstrophy_error_laminar"), 1e-14);
  EXPECT_NEAR(m.at("kinetic_energy_at_t5"), 0.118435751357, 1e-12);
  // The DNS's own budget: -dE/dt = 2 nu Z at its peak to its resolution's error.
  EXPECT_LT(std::abs(m.at("numerical_dissipation_at_peak")), 0.02);
}

TEST(TaylorGreen3D, ARecordThatStopsEarlyOrHoldsNanScoresNan) {
  const Scene s = tgv(16);
  Metrics early;
  taylor_green_3d_dissipation(s, dns_record("early", 5, 6.0), early);
  for (const char* name : {"dissipation_peak", "dissipation_peak_error",
                           "dissipation_peak_time_error", "numerical_dissipation_at_peak"}) {
    EXPECT_TRUE(std::isnan(early.at(name))) << name << " = " << early.at(name);
  }
  Metrics spoiled;
  taylor_green_3d_dissipation(s, dns_record("spoiled", 5, 20.0, 12.0), spoiled);
  for (const char* name : {"dissipation_peak", "dissipation_peak_error", "dissipation_error_max",
                           "energy_error_max"}) {
    EXPECT_TRUE(std::isnan(spoiled.at(name))) << name << " = " << spoiled.at(name);
  }
  Metrics empty;
  taylor_green_3d_dissipation(s, dns_record("empty", 5, -1.0), empty);
  for (const auto& [name, value] : empty) EXPECT_TRUE(std::isnan(value)) << name;
}

TEST(TaylorGreen3D, DecayRateIsSecondOrderOnUnevenSamples) {
  std::vector<double> errors;
  for (double h : {0.1, 0.05}) {
    std::vector<double> t, x;
    for (double s = 0.0; s <= 2.0; s += (t.size() % 2 ? 1.5 : 0.5) * h) {
      t.push_back(s);
      x.push_back(std::exp(-s));
    }
    const Rate r = decay_rate(t, x);
    double worst = 0.0;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      worst = std::max(worst, std::abs(r.value[i] - std::exp(-r.t[i])));
    }
    errors.push_back(worst);
  }
  EXPECT_GT(std::log2(errors[0] / errors[1]), 1.9) << errors[0] << " " << errors[1];
  // The parabola through the largest sample and its neighbours, 4.2 - 1.25 (t - 1.6)^2.
  const Peak p = series_peak({0.0, 1.0, 2.0, 3.0}, {1.0, 3.75, 4.0, 1.75});
  EXPECT_NEAR(p.time, 1.6, 1e-12);
  EXPECT_NEAR(p.value, 4.2, 1e-12);
  EXPECT_TRUE(std::isnan(series_peak({0.0, 1.0, 2.0}, {1.0, NAN, 0.5}).value));
}

TEST(TaylorGreen3D, StartingSpectrumIsOneShellInEverySolver) {
  // The field is the modes (+-1, +-1, +-1): |k| = sqrt 3, the shell k = 2 holds all of E = 1/8,
  // on the spectral solver's collocation points and on the Eulerian solver's own faces alike.
  const Scene s = tgv(16);
  for (const char* name : {"spectral", "eulerian"}) {
    auto solver = make_solver(name);
    solver->start(s, s.level(name, 0));
    ASSERT_EQ(spectrum_grid(s, *solver), 0) << "the scene asks for no spectrum";
    const Spectrum sp = energy_spectrum(s, *solver, 16);
    EXPECT_TRUE(check_parseval(sp).ok) << name << ": " << check_parseval(sp).message;
    EXPECT_FALSE(sp.windowed);
    EXPECT_NEAR(sp.shell_width, 1.0, 1e-15);
    ASSERT_GE(sp.energy.size(), 2u);
    EXPECT_NEAR(sp.energy[1], 0.125, 1e-14) << name;
    for (std::size_t m = 0; m < sp.energy.size(); ++m) {
      if (m != 1) EXPECT_LT(sp.energy[m], 1e-28) << name << " shell " << sp.k[m];
    }
  }
}

TEST(TaylorGreen3D, SpectraAtTimesAreNamedAndCheckedByTheirTime) {
  EXPECT_EQ(spectrum_file(9.0), "spectrum_t9.csv");
  EXPECT_EQ(spectrum_file(0.05), "spectrum_t0.05.csv");
  EXPECT_TRUE(is_metric_name("spectrum_error_t9"));
  EXPECT_TRUE(is_metric_name("spectrum_departure_wavenumber_t8.5"));
  EXPECT_FALSE(is_metric_name("spectrum_error_t"));
  EXPECT_FALSE(is_metric_name("spectrum_error_tnine"));
  EXPECT_FALSE(is_metric_name("enstrophy_t9"));
  EXPECT_EQ(split_spectrum_time("spectrum_error_t9").first, "spectrum_error");
  EXPECT_DOUBLE_EQ(split_spectrum_time("spectrum_error_t9").second, 9.0);
}

// The times the run loop lands on for the spectra: hit exactly, once each, and on a restart only
// those after the checkpoint.
TEST(TaylorGreen3D, SnapshotTimesAreLandedOnOnceAcrossARestart) {
  const Scene s = tgv(16, "{density: 1.0, viscosity: 6.25e-4}", 0.5);
  const auto root = std::filesystem::temp_directory_path() / "parallax-test-tgv3d-snapshots";
  std::filesystem::remove_all(root);
  auto options = [&](const std::string& name, std::vector<double>& seen) {
    RunOptions o;
    o.out_dir = root / name;
    o.progress = o.header = o.write_fields = false;
    o.snapshot_times = {0.1, 0.3};
    o.on_snapshot = [&seen](const Solver& solver, double t) {
      EXPECT_DOUBLE_EQ(solver.time(), t);
      seen.push_back(t);
    };
    return o;
  };
  std::vector<double> straight, first, second;
  {
    auto solver = make_solver("spectral");
    ASSERT_EQ(run(s, *solver, options("straight", straight)).summary.status, "ok");
  }
  ASSERT_EQ(straight.size(), 2u);
  EXPECT_NEAR(straight[0], 0.1, 1e-12);
  EXPECT_NEAR(straight[1], 0.3, 1e-12);
  RunOptions o = options("interrupted", first);
  {
    auto solver = make_solver("spectral");
    // The first step lands on t = 0.1 (the stable step at 16^3 is longer, 0.2 or more): stopped
    // right at the snapshot, which the restart must not take again.
    o.stop_after_steps = 1;
    const Summary stopped = run(s, *solver, o).summary;
    ASSERT_EQ(stopped.status, "stopped");
    EXPECT_NEAR(stopped.time, 0.1, 1e-12);
  }
  ASSERT_EQ(first.size(), 1u);
  RunOptions again = options("interrupted", second);
  again.restart = true;
  {
    auto solver = make_solver("spectral");
    ASSERT_EQ(run(s, *solver, again).summary.status, "ok");
  }
  ASSERT_EQ(second.size(), 1u);
  EXPECT_NEAR(second[0], 0.3, 1e-12);
}

}  // namespace
}  // namespace parallax
