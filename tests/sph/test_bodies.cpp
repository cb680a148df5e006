// Bodies and open boundaries in SPH (sph/walls.h build_bodies, sph/open_boundaries.h,
// sph/body_forces.h): the rings of boundary particles hold the annulus they stand for, a channel's
// particles in, out and inside balance exactly, a fluid particle inside a body stops the run,
// and an inflow too fast for the speed of sound is warned about or refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "core/errors.h"
#include "core/run.h"
#include "rig.h"
#include "sph/body_forces.h"
#include "sph/solver.h"
#include "tests/scene_checks.h"

namespace parallax::sph::test {
namespace {

// The DFG channel (Schäfer & Turek 1996) at a coarse spacing, with or without its cylinder.
std::string channel(double spacing, double inflow, bool body, const std::string& extra = "") {
  return "name: channel\nfluid: {density: 1.0, viscosity: 1.0e-3" + extra +
         "}\n"
         "domain: {box: [[0, 0], [2.2, 0.41]], left: {inflow: {profile: parabolic, velocity: " +
         std::to_string(inflow) + "}}, right: outflow, bottom: wall, top: wall}\n" +
         (body ? "bodies: [{name: cylinder, circle: {center: [0.2, 0.2], radius: 0.05}}]\n"
                 "monitor: {forces: [cylinder]}\n"
               : "") +
         "time: {end: 0.5}\nsolvers: {sph: {levels: [{spacing: " + std::to_string(spacing) +
         "}]}}\n";
}

TEST(SphBodies, RingsHoldTheAnnulusTheyStandFor) {
  Rig r = make_rig(channel(0.005, 0.3, true));
  WallParticles& w = r.system->walls;
  const long sides = w.size();
  build_bodies(r.scene, r.settings, w);
  const double R = 0.05, dx = r.settings.dx, inner = R - wall_layers(r.settings) * dx;
  double volume = 0.0;
  long on_body = 0;
  for (long k = sides; k < w.size(); ++k) {
    const double rx = w.x[0][k] - 0.2, ry = w.x[1][k] - 0.2, rr = std::hypot(rx, ry);
    EXPECT_LT(rr, R) << "boundary particle " << k << " outside the circle";
    EXPECT_GT(rr, inner);
    volume += w.volume[k];
    on_body += w.on_body[k] == 1.0 ? 1 : 0;
    EXPECT_DOUBLE_EQ(w.mass[k], r.settings.rho0 * w.volume[k]);
  }
  EXPECT_EQ(on_body, w.size() - sides);
  EXPECT_NEAR(volume, M_PI * (R * R - inner * inner), 1e-12);
  // No fluid particle starts inside the body.
  for (long i = 0; i < r.system->fluid.size(); ++i) {
    EXPECT_GE(std::hypot(r.system->fluid.x[0][i] - 0.2, r.system->fluid.x[1][i] - 0.2), R);
  }
}

TEST(SphBodies, ChannelParticlesBalanceExactly) {
  const auto dir = scene_testing::scratch("sph", "channel-balance");
  const Scene scene = parse_scene(channel(0.01, 0.3, false), "channel.yaml", {}, solver_schemas());
  SphSolver solver;
  RunOptions options;
  options.out_dir = dir;
  options.progress = false;
  options.header = false;
  options.write_fields = false;
  const RunResult r = run(scene, solver, options);
  ASSERT_EQ(r.summary.status, "ok") << r.summary.message;
  const Metrics& m = r.summary.metrics;
  EXPECT_GT(m.at("particles_inflow"), 300.0);
  EXPECT_GT(m.at("particles_outflow"), 300.0);
  EXPECT_EQ(m.at("particles_lost"), 0.0);
  EXPECT_EQ(m.at("particle_count_imbalance"), 0.0);
  // The inflow lattice carries U H / dx^2 particles a second: 0.2 * 0.41 / 1e-4 = 820.
  EXPECT_NEAR(m.at("particles_inflow") / 0.5, 820.0, 0.05 * 820.0);
  EXPECT_NEAR(m.at("fluid_volume_ratio"), 1.0, 0.01);
}

// The DFG 2D-2 geometry at Re = 1000 (nu = 1e-4), coarse: it runs with bounded energy and finite
// metrics, or stops `unstable` with a message (the run loop keeps the last good state's fields).
TEST(SphBodies, HighReynoldsNumberRunsBoundedOrStopsCleanly) {
  const auto dir = scene_testing::scratch("sph", "channel-re1000");
  std::string yaml = channel(0.01, 1.5, true);
  yaml.replace(yaml.find("viscosity: 1.0e-3"), 17, "viscosity: 1.0e-4");
  yaml.replace(yaml.find("end: 0.5"), 8, "end: 1.0");
  const Scene scene = parse_scene(yaml, "re1000.yaml", {}, solver_schemas());
  SphSolver solver;
  RunOptions options;
  options.out_dir = dir;
  options.progress = false;
  options.header = false;
  const RunResult r = run(scene, solver, options);
  if (r.summary.status == "ok") {
    // The inflow's kinetic energy through the channel is ~ rho U_mean^2 H L / 2 = 0.45 J/m; a
    // blow-up would exceed it by orders of magnitude.
    EXPECT_LT(r.summary.metrics.at("kinetic_energy"), 2.0);
    EXPECT_LT(r.summary.metrics.at("max_velocity"), 10.0);
    for (const auto& [name, value] : r.summary.metrics) {
      EXPECT_FALSE(std::isnan(value)) << name << " is NaN";
    }
  } else {
    EXPECT_EQ(r.summary.status, "unstable");
    EXPECT_FALSE(r.summary.message.empty());
  }
}

// A channel run with a body stopped at a checkpoint and restarted ends where an uninterrupted one
// does: buffers, counters, the force history and the wake's mean ride in the checkpoint.
TEST(SphBodies, RestartedChannelRunEqualsUninterruptedOne) {
  const auto root = scene_testing::scratch("sph", "channel-restart");
  std::filesystem::remove_all(root);
  std::string yaml = channel(0.01, 0.3, true);
  yaml.replace(yaml.find("end: 0.5"), 8, "end: 0.2");
  const Scene scene = parse_scene(yaml, "restart.yaml", {}, solver_schemas());
  auto go = [&](const std::string& dir, std::optional<long> stop, bool restart) {
    SphSolver solver;
    RunOptions o;
    o.out_dir = root / dir;
    o.progress = o.header = false;
    o.write_fields = false;
    o.stop_after_steps = stop;
    o.restart = restart;
    return run(scene, solver, o);
  };
  const RunResult whole = go("whole", std::nullopt, false);
  ASSERT_EQ(whole.summary.status, "ok") << whole.summary.message;
  go("split", whole.summary.steps / 2, false);
  const RunResult second = go("split", std::nullopt, true);
  ASSERT_EQ(second.summary.status, "ok") << second.summary.message;
  EXPECT_EQ(second.summary.steps, whole.summary.steps);
  for (const char* m : {"kinetic_energy", "drag_coefficient", "drag_coefficient_surface",
                        "particles_inflow", "particles_outflow", "fluid_particles",
                        "recirculation_length", "particle_count_imbalance"}) {
    ASSERT_TRUE(whole.summary.metrics.count(m)) << m;
    const double a = whole.summary.metrics.at(m), b = second.summary.metrics.at(m);
    EXPECT_NEAR(a, b, 1e-12 * std::abs(a)) << m;
  }
}

TEST(SphBodies, AFluidParticleInsideABodyStopsTheRun) {
  Rig r = make_rig(channel(0.01, 0.3, true));
  EXPECT_NO_THROW(check_no_crossing(r.scene, *r.system));
  r.system->fluid.x[0][0] = 0.2 + 0.01;
  r.system->fluid.x[1][0] = 0.2;
  try {
    check_no_crossing(r.scene, *r.system);
    ADD_FAILURE() << "a fluid particle 1 cm from the centre did not stop the run";
  } catch (const SolverUnstable& e) {
    EXPECT_NE(std::string(e.what()).find("crossed into body 'cylinder'"), std::string::npos)
        << e.what();
  }
}

// The pairing warning is the cubic spline's: the wave scenes' own h = 2 dx with the Wendland kernel
// is not warned (Dehnen & Aly 2012: Wendland kernels do not pair), the same h with the spline is.
TEST(SphSettings, OnlyTheCubicSplineIsWarnedOfPairing) {
  for (const char* kernel : {"wendland_c2", "wendland_c4", "cubic_spline"}) {
    SCOPED_TRACE(kernel);
    const Scene scene = load_scene_file(scene_testing::case_file("gerstner-deep"),
                                        {std::string("solvers.sph.kernel=") + kernel});
    const Settings s = resolve_settings(scene, scene.level("sph", 0));
    EXPECT_EQ(s.h_over_dx, 2.0);
    const bool warned = std::any_of(s.warnings.begin(), s.warnings.end(), [](const auto& w) {
      return w.find("tend to pair") != std::string::npos;
    });
    EXPECT_EQ(warned, std::string(kernel) == "cubic_spline");
  }
}

TEST(SphBodies, InflowFastAgainstTheSoundSpeedIsWarnedOrRefused) {
  // c0 = 3 m/s: an inflow peak of 0.5 m/s is above c0/10, one of 1.5 m/s above c0/3.
  const Scene warned =
      parse_scene(channel(0.01, 0.5, false, ", sound_speed: 3.0"), "w.yaml", {}, solver_schemas());
  const Settings s = resolve_settings(warned, warned.level("sph", 0));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("above c0/10"), std::string::npos) << s.warnings[0];
  const Scene refused =
      parse_scene(channel(0.01, 1.5, false, ", sound_speed: 3.0"), "r.yaml", {}, solver_schemas());
  try {
    resolve_settings(refused, refused.level("sph", 0));
    ADD_FAILURE() << "an inflow at half the speed of sound was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above c0/3 = 1 m/s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace parallax::sph::test
