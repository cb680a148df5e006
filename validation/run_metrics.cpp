#include "validation/run_metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/analytic/exact_flow.h"
#include "core/analytic/gerstner.h"
#include "core/analytic/taylor_green.h"
#include "core/nan_max.h"
#include "core/scales.h"
#include "validation/dissipation.h"
#include "validation/reference_data.h"

namespace parallax {

namespace {

Vec box_point(const Scene& s, double fx, double fy) {
  const Domain& d = s.domain;
  return Vec(d.lo[0] + fx * d.length(0), d.lo[1] + fy * d.length(1), 0.0);
}

double deviation_along(const Scene& s, const Solver& solver, const Table& table, bool vertical,
                       const std::string& column) {
  const auto where = table.column(vertical ? "y" : "x"), ref = table.column(column);
  std::vector<Vec> points, u(where.size());
  for (double w : where) points.push_back(vertical ? box_point(s, 0.5, w) : box_point(s, w, 0.5));
  solver.sample_velocity(points, u);
  const double lid = velocity_scale(s);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = max_or_nan(worst, std::abs(u[i][vertical ? 0 : 1] / lid - ref[i]));
  }
  return worst;
}

}  // namespace

void gerstner_gauges(const Scene& s, const MonitorLog& log, Metrics& m) {
  if (s.monitor.gauges.empty()) return;
  const Gerstner wave = Gerstner::from_scene(s);
  const auto t = log.column("t");
  double worst = t.empty() ? NAN : 0.0, period_error = worst;
  for (const auto& g : s.monitor.gauges) {
    const auto eta = log.column("gauge_" + g.name);
    if (eta.size() != t.size()) worst = period_error = NAN;
    for (std::size_t i = 0; i < std::min(t.size(), eta.size()); ++i) {
      worst = max_or_nan(worst, std::abs(eta[i] - wave.surface_elevation(g.x, t[i])));
    }
    period_error =
        max_or_nan(period_error, std::abs(wave.period() / crossing_period(t, eta) - 1.0));
  }
  m["surface_elevation_error"] = worst / wave.amplitude();
  m["phase_speed_error"] = period_error;
}

void gerstner_linear_instability(const Scene& s, double time, Metrics& m) {
  const auto* w = s.initial_as<GerstnerState>();
  // More than one wavelength in the box admits subharmonics, which the analysis does not hold.
  if (!w || std::abs(s.domain.length(0) / w->wavelength - 1.0) > 1e-9) return;
  const Gerstner wave = Gerstner::from_scene(s);
  const double two_pi = 2.0 * std::numbers::pi;
  const double kh = wave.k() * s.domain.length(1);
  const bool analysed_depth =
      std::abs(kh / two_pi - 1.0) < 1e-9 && s.domain.side(Side::bottom).kind == BoundaryKind::exact;
  const Table t = read_table(reference_dir() / "gerstner_linear_stability_2d.csv");
  const auto ka = t.column("steepness"), ratio = t.column("rate_over_omega");
  const auto depth_dependent = t.column("depth_dependent");
  for (std::size_t i = 0; i < ka.size(); ++i) {
    if (std::abs(ka[i] - w->steepness) > 1e-9) continue;
    if (depth_dependent[i] != 0.0 ? !analysed_depth : kh < two_pi * (1.0 - 1e-9)) continue;
    const double rate = ratio[i] * wave.omega();
    m["linear_instability_rate"] = rate;
    m["linear_instability_efolds"] = rate * time;
  }
}

void dam_break_front(const Scene& s, const MonitorLog& log, Metrics& m) {
  const auto* column = s.initial_as<ColumnState>();
  const auto front = log.column("front_position");
  if (!column || !s.reference.dam_break) return;
  const double width = column->hi[0] - column->lo[0], g = s.gravity->norm();
  std::vector<double> big_t, z;
  for (double t : log.column("t")) big_t.push_back(t * std::sqrt(2.0 * g / width));
  for (double x : front) z.push_back((x - column->lo[0]) / width);
  std::vector<std::string> sets;
  if (*s.reference.dam_break != "martin_moyce") sets.push_back("koshizuka_oka_1996");
  if (*s.reference.dam_break != "koshizuka_oka") sets.push_back("martin_moyce_1952");
  // A reference point the record does not reach (or a record without the front) makes the error
  // unknown: NaN, not the largest of the points that were reached.
  double worst = z.size() == big_t.size() ? 0.0 : NAN;
  for (const auto& set : sets) {
    const Table ref = read_table(reference_dir() / ("dam_break_front_" + set + ".csv"));
    const auto rt = ref.column("T"), rz = ref.column("Z");
    for (std::size_t i = 0; i < rt.size(); ++i) {
      if (rt[i] <= 0.0 || rt[i] > 2.5 + 1e-9) continue;
      worst = max_or_nan(worst, std::abs(interpolate(big_t, z, rt[i]) / rz[i] - 1.0));
    }
  }
  m["front_position_error_max"] = worst;
}

double crossing_period(const std::vector<double>& t, const std::vector<double>& x) {
  if (x.size() < 3) return NAN;
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if (a < 0.0 && b >= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
  }
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double ghia_max_deviation(const Scene& s, const Solver& solver) {
  const std::string column = *s.reference.ghia;
  const Table u = read_table(reference_dir() / "ghia1982_u_vertical_centerline.csv");
  const Table v = read_table(reference_dir() / "ghia1982_v_horizontal_centerline.csv");
  return std::max(deviation_along(s, solver, u, true, column),
                  deviation_along(s, solver, v, false, column));
}

namespace {

// The extremum of a centre-line velocity component: sampled at 1001 points, then refined by the
// parabola through the extreme sample and its two neighbours.
double centreline_extremum(const Scene& s, const Solver& solver, bool vertical, int component,
                           double sign) {
  const int n = 1001;
  std::vector<Vec> points, u(n);
  for (int i = 0; i < n; ++i) {
    const double w = static_cast<double>(i) / (n - 1);
    points.push_back(vertical ? box_point(s, 0.5, w) : box_point(s, w, 0.5));
  }
  solver.sample_velocity(points, u);
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) f[i] = sign * u[i][component] / velocity_scale(s);
  if (std::any_of(f.begin(), f.end(), [](double v) { return !std::isfinite(v); })) return NAN;
  const auto best = static_cast<int>(std::max_element(f.begin(), f.end()) - f.begin());
  if (best == 0 || best == n - 1) return sign * f[best];
  const double a = f[best - 1], b = f[best], c = f[best + 1], curve = a - 2 * b + c;
  const double peak = curve < 0 ? b - 0.125 * (c - a) * (c - a) / curve : b;
  return sign * peak;
}

}  // namespace

Metrics botella_peyret_extrema(const Scene& s, const Solver& solver) {
  const Table ref = read_table(reference_dir() / "botella_peyret_1998_cavity_re1000_extrema.csv");
  const auto value = ref.column("value");
  Metrics m;
  m["centreline_u_min"] = centreline_extremum(s, solver, true, 0, -1.0);
  m["centreline_v_max"] = centreline_extremum(s, solver, false, 1, 1.0);
  m["centreline_v_min"] = centreline_extremum(s, solver, false, 1, -1.0);
  m["botella_max_deviation"] = max_or_nan(max_or_nan(std::abs(m["centreline_u_min"] - value.at(0)),
                                                     std::abs(m["centreline_v_max"] - value.at(1))),
                                          std::abs(m["centreline_v_min"] - value.at(2)));
  return m;
}

std::vector<Vec> fluid_samples(const Scene& s, int n, double t) {
  const auto flow = make_exact_flow(s);
  const Vec margin(0.0, s.domain.length(1) / n, 0.0);
  std::vector<Vec> points;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec x = box_point(s, (i + 0.5) / n, (j + 0.5) / n);
      if (!flow || (flow->in_fluid(x, t) && flow->in_fluid(x + margin, t))) points.push_back(x);
    }
  }
  return points;
}

double velocity_error_l2_sampled(const Scene& s, const Solver& solver, int n) {
  const auto flow = make_exact_flow(s);
  const double t = solver.time();
  const std::vector<Vec> points = fluid_samples(s, n, t);
  std::vector<Vec> u(points.size());
  solver.sample_velocity(points, u);
  double err = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec exact = flow->velocity(points[i], t);
    err += (u[i] - exact).squaredNorm();
    norm += exact.squaredNorm();
  }
  if (points.empty()) return NAN;
  return norm > 0.0 ? std::sqrt(err / norm) : std::sqrt(err / static_cast<double>(points.size()));
}

namespace {

double sampled_kinetic_energy(const std::vector<Vec>& u) {
  double sum = 0.0;
  for (const Vec& v : u) sum += 0.5 * v.squaredNorm();
  return u.empty() ? NAN : sum / static_cast<double>(u.size());
}

void taylor_green_decay(const Scene& s, const Solver& solver, const MonitorLog& log, Metrics& m) {
  const TaylorGreen tg = TaylorGreen::from_scene(s);
  const double exact_rate = 4.0 * *s.fluid.viscosity * tg.wavenumber() * tg.wavenumber();
  const auto t = log.column("t"), e = log.column("kinetic_energy");
  if (t.size() < 2 || !(t.back() > t.front())) return;
  const double span = t.back() - t.front();
  // Shared: the solver's velocity sampled at the end on the common points, against the exact
  // initial field on the same points (every solver starts from it).
  const auto flow = make_exact_flow(s);
  const std::vector<Vec> points = fluid_samples(s, 64, solver.time());
  std::vector<Vec> u(points.size()), u0(points.size());
  solver.sample_velocity(points, u);
  for (std::size_t i = 0; i < points.size(); ++i) u0[i] = flow->velocity(points[i], t.front());
  const double rate = -std::log(sampled_kinetic_energy(u) / sampled_kinetic_energy(u0)) /
                      (solver.time() - t.front());
  m["kinetic_energy_decay_rate"] = rate;
  m["kinetic_energy_decay_error"] = std::abs(rate / exact_rate - 1.0);
  // Native: the solver's own kinetic energy (monitor.csv), first row to last.
  const double native = -std::log(e.back() / e.front()) / span;
  m["kinetic_energy_decay_rate_native"] = native;
  m["kinetic_energy_decay_error_native"] = std::abs(native / exact_rate - 1.0);
}

// Decaying turbulence: of the energy lost over the run, the share the viscous term does not
// account for, 1 - int 2 nu Z dt / (E(0) - E(T)) with Z the solver's own enstrophy (monitor.csv,
// trapezoidal in time). The scheme's own dissipation (or, below zero, its energy gain); NaN for a
// solver that monitors no enstrophy.
}  // namespace

std::vector<Vortex> vortices(const Scene& s, const Solver& solver, int n, double fraction) {
  const Domain& d = s.domain;
  const double hx = d.length(0) / n, hy = d.length(1) / n;
  std::vector<Vec> points;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      points.emplace_back(d.lo[0] + (i + 0.5) * hx, d.lo[1] + (j + 0.5) * hy, 0.0);
    }
  }
  std::vector<Vec> u(points.size());
  solver.sample_velocity(points, u);
  auto index = [n](int i, int j) {
    return static_cast<std::size_t>((j + n) % n) * n + static_cast<std::size_t>((i + n) % n);
  };
  // Okubo–Weiss: W = s_n^2 + s_s^2 - w^2, negative where rotation beats strain.
  std::vector<double> ow(points.size()), w(points.size());
  double strongest = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec ux = (u[index(i + 1, j)] - u[index(i - 1, j)]) / (2 * hx);
      const Vec uy = (u[index(i, j + 1)] - u[index(i, j - 1)]) / (2 * hy);
      if (!ux.allFinite() || !uy.allFinite()) return {};
      const double sn = ux[0] - uy[1], ss = ux[1] + uy[0], vort = ux[1] - uy[0];
      ow[index(i, j)] = sn * sn + ss * ss - vort * vort;
      w[index(i, j)] = vort;
      strongest = std::max(strongest, -ow[index(i, j)]);
    }
  }
  // Connected regions (8 neighbours, across the periodic sides) of W < -fraction max(-W).
  const double cut = -fraction * strongest;
  std::vector<char> seen(points.size(), 0);
  std::vector<Vortex> out;
  for (std::size_t start = 0; start < points.size(); ++start) {
    if (seen[start] || !(ow[start] < cut)) continue;
    Vortex v{points[start], w[start], 0};
    std::vector<std::size_t> stack = {start};
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      ++v.cells;
      if (std::abs(w[p]) > std::abs(v.w)) v.x = points[p], v.w = w[p];
      const int i = static_cast<int>(p % n), j = static_cast<int>(p / n);
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const std::size_t q = index(i + di, j + dj);
          if (!seen[q] && ow[q] < cut) seen[q] = 1, stack.push_back(q);
        }
      }
    }
    out.push_back(v);
  }
  return out;
}

Metrics run_metrics(const Scene& s, const Solver& solver, const MonitorLog& log) {
  Metrics m = solver.metrics();
  if (s.reference.ghia) m["ghia_max_deviation"] = ghia_max_deviation(s, solver);
  if (s.reference.ghia && *s.reference.ghia == "Re1000") m.merge(botella_peyret_extrema(s, solver));
  // The shared estimators: one formula on the same points and times for every solver, replacing
  // any value a solver reports under the same name (its own estimator is named *_native).
  const bool exact = solver.name() == "exact";
  if (!exact && make_exact_flow(s)) {
    m["velocity_error_l2"] = velocity_error_l2_sampled(s, solver, 64);
  }
  if (s.initial_as<TaylorGreenState>() && s.fluid.viscous()) taylor_green_decay(s, solver, log, m);
  if (s.initial_as<GerstnerState>() && !exact) gerstner_gauges(s, log, m);
  if (!exact) gerstner_linear_instability(s, solver.time(), m);
  dam_break_front(s, log, m);
  if (s.initial_as<TurbulenceState>()) numerical_dissipation(s, log, m);
  if (s.initial_as<TaylorGreen3DState>()) {
    numerical_dissipation(s, log, m);
    taylor_green_3d_dissipation(s, log, m);
  }
  if (s.initial_as<ShearLayerState>()) {
    // On the solver's own grid (or particle lattice): interpolation to a finer grid would add
    // extrema of its own.
    const ResolutionInfo r = solver.resolution();
    const int n = r.cells.size() >= 2 ? static_cast<int>(r.cells[0])
                                      : static_cast<int>(std::lround(std::sqrt(r.particles)));
    const auto found = vortices(s, solver, n, 0.2);
    m["vortex_count"] = found.empty() ? NAN : static_cast<double>(found.size());
  }
  return m;
}

}  // namespace parallax
