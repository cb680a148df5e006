// SpectralLabelSolver: set-up, stepping, monitors, output and checkpoints (spectral_solver.h).
#include "lagrangian/spectral_solver.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/nan_max.h"
#include "core/output.h"
#include "core/parallel.h"
#include "lagrangian/label_solver.h"
#include "lagrangian/q2_element.h"

namespace parallax::lagrangian {

namespace {

std::vector<double> values(const Field& f) {
  return {f.data(), f.data() + f.size()};
}

Field field(const std::vector<double>& v, int rows, int cols) {
  if (static_cast<long>(v.size()) != static_cast<long>(rows) * cols)
    throw InputError("the checkpoint's label arrays do not match this label grid");
  return Eigen::Map<const Eigen::MatrixXd>(v.data(), rows, cols);
}

}  // namespace

Support SpectralLabelSolver::supports(const Scene& scene) const {
  std::string why;
  const auto flow = make_label_flow(scene, &why);
  if (!flow) return Support::no(why);
  if (!flow->wave()) {
    return Support::no(
        "scheme spectral solves free-surface waves with a prescribed bottom line (gerstner-deep); "
        "use scheme q2 for this scene");
  }
  if (scene.fluid.viscous()) {
    return Support::no(
        "scheme spectral conserves the Cauchy invariant, so it is inviscid; use scheme q2 for a "
        "viscous scene");
  }
  if (!scene.gravity || std::abs((*scene.gravity)[0]) > 0.0) {
    return Support::no("scheme spectral needs gravity along -y");
  }
  return Support::yes();
}

// Read from the built grid and step: this solver's when started on the scene, else those built
// for the scene's first level.
std::vector<Term> SpectralLabelSolver::terms(const Scene& scene) const {
  if (step_ && scene_ == &scene) return built_terms();
  SpectralLabelSolver probe(schema_);
  probe.start(scene, scene.level("lagrangian", 0));
  return probe.built_terms();
}

std::vector<Term> SpectralLabelSolver::built_terms() const {
  return {{"label dynamics",
           "vorticity scheme: J = J0 and the Cauchy invariant J w = J0 w0 per cell (midpoint), " +
               grid_->describe()},
          {"free surface", "momentum along b = 0 (p = p_atm), centred second difference in time"},
          {"gravity", fmt::format("g = {:g} m/s^2 along -y, in the surface momentum and the "
                                  "recovered pressure",
                                  g_)},
          {"bottom label line", "its height moves on the exact Gerstner orbits"}};
}

std::vector<StabilityBound> SpectralLabelSolver::bounds(const Scene& scene,
                                                        const Resolution& level) const {
  std::string why;
  const auto flow = make_label_flow(scene, &why);
  if (!flow || !scene.gravity) return {};
  const auto [na, nb] = element_counts(scene, level);
  const LabelGridSpec g = flow->grid(na, nb, 1.0);
  // The surface's shortest wave, mode na / 2, in the centred second difference.
  const double kmax = std::numbers::pi * na / g.length_a;
  return {{"surface gravity wave (centred difference)",
           2.0 / std::sqrt(scene.gravity->norm() * kmax), "2 / sqrt(g pi n_a / L)"}};
}

void SpectralLabelSolver::start(const Scene& scene, const Resolution& level) {
  const Support s = supports(scene);
  if (!s.ok)
    throw InputError(fmt::format("{}: solvers.lagrangian.scheme: {}", scene.file, s.reason));
  if (ranks() > 1) {
    throw InputError(fmt::format(
        "{}: solvers.lagrangian.scheme spectral runs on one MPI rank (its operators are global); "
        "run it without mpirun, or use scheme q2",
        scene.file));
  }
  // The dense products and LU here are small (a few hundred unknowns): Eigen's OpenMP threads
  // cost more than they give (measured 36 s against 23 s for 40 000 steps of 17 x 16 labels).
  Eigen::setNbThreads(1);
  scene_ = &scene;
  std::string why;
  flow_ = make_label_flow(scene, &why);
  const Options o = scene_options(scene, options());
  distortion_limit_ = o.number("distortion_limit");
  grid_scale_limit_ = o.number("grid_scale_limit");
  const auto [na, nb] = element_counts(scene, level);
  if (na < 3 || nb < 2) {
    throw InputError(fmt::format(
        "{}: scheme spectral needs at least 3 label nodes in a and 2 Chebyshev intervals in b",
        scene.file));
  }
  const LabelGridSpec spec = flow_->grid(na, nb, 1.0);
  const double depth = spec.b_edges.back() - spec.b_edges.front();
  const RowPoints row_points =
      o.text("rows") == "legendre" ? RowPoints::legendre : RowPoints::chebyshev;
  grid_ = std::make_unique<SpectralGrid>(na, nb, spec.a0, spec.length_a, depth, row_points,
                                         o.flag("dealias"));
  rho_ = scene.fluid.density;
  g_ = scene.gravity->norm();
  const int rows = grid_->rows();
  Field x(rows, na), y(rows, na), vx(rows, na), vy(rows, na);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < na; ++i) {
      const double a = grid_->a(i), b = grid_->b(j);
      const Vec p = flow_->initial_position(a, b), u = flow_->initial_velocity(a, b);
      x(j, i) = p[0] - a, y(j, i) = p[1] - b, vx(j, i) = u[0], vy(j, i) = u[1];
    }
  }
  const Gerstner& wave = *flow_->wave();
  auto bottom = [g = grid_.get(), &wave](double t) {
    Eigen::RowVectorXd row(g->na());
    for (int i = 0; i < g->na(); ++i) row[i] = wave.position(g->a(i), g->b(0), t)[1] - g->b(0);
    return row;
  };
  CauchyStepOptions co;
  co.tolerance = o.number("constraint_tolerance");
  co.max_iterations = static_cast<int>(o.integer("max_iterations"));
  step_ = std::make_unique<CauchyStep>(*grid_, g_, bottom, co);
  state_ = SpectralState{};
  state_.x = x, state_.y = y, state_.vx = vx, state_.vy = vy;
  state_.ax = Field::Zero(rows, na), state_.ay = Field::Zero(rows, na);
  ax_older_ = state_.ax, ay_older_ = state_.ay;
  step_->start(state_);
  const double cfl = level.cfl.value_or(scene.time.cfl);
  static_dt_ = INFINITY;
  for (const auto& b : bounds(scene, level)) static_dt_ = std::min(static_dt_, cfl * b.dt);
  distortion_time_ = NAN;
  steps_ = 0;
  dt_older_ = 0.0;
  // A solver started again begins a new run: no maxima or work carried over.
  e0_ = ek0_ = drift_max_ = jacobian_max_ = pointwise_max_ = cauchy_max_ = 0.0;
  cauchy_drift_max_ = weber_max_ = distortion_max_ = nyquist_max_ = 0.0;
  reference_dt_ = bottom_work_ = 0.0;
  observe(true);
}

void SpectralLabelSolver::advance(double dt) {
  const Field ax = state_.ax, ay = state_.ay;
  const double dt_before = state_.dt_prev;
  try {
    step_->step(state_, dt);
  } catch (const SolverFailure& e) {
    // A step that cannot be solved on a map that was already unresolved (grid_scale_limit lifted
    // past the default, as to watch an instability grow) is the instability's end, not a fault of
    // the solve: unstable, with the grid-scale power that the default bound would have stopped.
    if (!(last_.nyquist > kResolvedGridScalePower)) throw;
    throw SolverUnstable(fmt::format(
        "{}; before the step the highest Fourier mode in a held {:.3g} of the node velocities' "
        "power, past the {:g} up to which the map counts as resolved (the default of "
        "grid_scale_limit): the growth broke the step",
        e.what(), last_.nyquist, kResolvedGridScalePower));
  }
  ax_older_ = ax, ay_older_ = ay, dt_older_ = dt_before;
  ++steps_;
  // The prescribed bottom line works on the fluid: the energy balance of the step energies
  // E(t_{n+1/2}) - E(t_{1/2}) = sum over the steps' starts t_n (n >= 1) of P(t_n) (dt_{n-1} +
  // dt_n) / 2.
  if (steps_ >= 2) bottom_work_ += bottom_power() * 0.5 * (dt_before + dt);
  const double before = last_.distortion;
  observe(false);
  if (last_.nyquist > grid_scale_limit_) {
    throw SolverUnstable(fmt::format(
        "grid-scale growth: the highest Fourier mode in a holds {:.3g} of the node velocities' "
        "power (bound {:g}, option grid_scale_limit) at t = {:.6g} s; the label map is no longer "
        "resolved, so the run stops here",
        last_.nyquist, grid_scale_limit_, state_.t));
  }
  const double now = last_.distortion;
  if (!(now > distortion_limit_) && std::isfinite(now)) return;
  const double w =
      std::isfinite(now) && now > before ? (distortion_limit_ - before) / (now - before) : 1.0;
  distortion_time_ = state_.t - dt + std::clamp(w, 0.0, 1.0) * dt;
  throw SolverUnstable(
      fmt::format("the label map is too distorted: max cond(dX/da) = {:.4g} passed the bound {:g} "
                  "(option distortion_limit) at t = {:.6g} s",
                  now, distortion_limit_, distortion_time_));
}

SpectralSnapshot SpectralLabelSolver::measure() const {
  const SpectralGrid& g = *grid_;
  const Gerstner& wave = *flow_->wave();
  const SpectralState& s = state_;
  const int na = g.na(), nb = g.nb();
  SpectralSnapshot out;
  const Field u = s.velocity_x(), v = s.velocity_y();
  const Field uc = g.at_cells(u), vc = g.at_cells(v), yc = g.at_cells(s.y);  // Y - b
  const SpectralGrid::Gradient grad = g.gradient(s.x, s.y);
  const auto& [xa, xb, ya, yb] = grad;
  const Eigen::VectorXd& j0 = step_->jacobian0();
  // J as the step holds it (with dealiased products, its na Fourier modes along a), against J0:
  // the Newton tolerance. The pointwise product at the rows, against J0(b): the discretisation.
  const Eigen::VectorXd held = step_->jacobian(grad);
  // The invariant of the last step (its midpoint), or the initial one before any step.
  Eigen::VectorXd jw = step_->cauchy0();
  if (steps_ > 0) {
    const double dt = s.dt_prev;
    jw = step_->cauchy(g.gradient(s.x - dt * s.vx, s.y - dt * s.vy), s.vx, s.vy);
  }
  double err = 0, norm = 0;
  for (int m = 0; m < nb; ++m) {
    const double b = g.gauss_b(m);
    for (int i = 0; i < na; ++i) {
      const long c = static_cast<long>(m) * na + i;
      const double a = g.a(i), w = g.weight(m) * j0[c],
                   jac = xa(m, i) * yb(m, i) - xb(m, i) * ya(m, i);
      out.kinetic += 0.5 * rho_ * w * (uc(m, i) * uc(m, i) + vc(m, i) * vc(m, i));
      out.potential += rho_ * g_ * w * (yc(m, i) + b);
      const Vec exact = wave.label_velocity(a, b, s.t);
      err += w * (std::pow(uc(m, i) - exact[0], 2) + std::pow(vc(m, i) - exact[1], 2));
      norm += w * exact.squaredNorm();
      out.jacobian_error = max_or_nan(out.jacobian_error, std::abs(held[c] - j0[c]));
      out.jacobian_pointwise = max_or_nan(out.jacobian_pointwise, std::abs(jac - wave.jacobian(b)));
      out.cauchy_error = max_or_nan(out.cauchy_error, std::abs(jw[c] - wave.cauchy_invariant(b)));
      out.cauchy_drift = max_or_nan(out.cauchy_drift, std::abs(jw[c] - step_->cauchy0()[c]));
      out.distortion =
          std::max(out.distortion, condition_number(xa(m, i), xb(m, i), ya(m, i), yb(m, i)));
      // Weber: u . X_a = w(b) + phi_a, u . X_b = phi_b with phi = (wA/k) e^{kb} sin(theta).
      const double th = wave.k() * (a - g.a(0)) - wave.omega() * s.t;
      const double cw = wave.omega() * wave.orbit_radius(b);
      const double ra =
          uc(m, i) * xa(m, i) + vc(m, i) * ya(m, i) - wave.weber_w(b) - cw * std::cos(th);
      const double rb = uc(m, i) * xb(m, i) + vc(m, i) * yb(m, i) - cw * std::sin(th);
      out.weber_error = max_or_nan(out.weber_error, std::hypot(ra, rb));
    }
  }
  out.velocity_error = norm > 0 ? std::sqrt(err / norm) : std::sqrt(err);
  if (steps_ > 0) {
    const Field uh = g.at_cells(s.vx), vh = g.at_cells(s.vy);
    const Field yh = g.at_cells(s.y - 0.5 * s.dt_prev * s.vy);
    out.step_energy = 0.0;
    for (int m = 0; m < nb; ++m) {
      for (int i = 0; i < na; ++i) {
        const double w = g.weight(m) * j0[static_cast<long>(m) * na + i];
        out.step_energy +=
            rho_ * w *
            (0.5 * (uh(m, i) * uh(m, i) + vh(m, i) * vh(m, i)) + g_ * (yh(m, i) + g.gauss_b(m)));
      }
    }
  }
  const double ws = flow_->vorticity_scale();
  out.cauchy_error /= ws, out.cauchy_drift /= ws;
  out.weber_error /= flow_->velocity_scale();
  for (int j = 0; j <= nb; ++j) {
    for (int i = 0; i < na; ++i) {
      const Vec e =
          wave.position(g.a(i), g.b(j), s.t) - Vec(g.a(i) + s.x(j, i), g.b(j) + s.y(j, i), 0.0);
      out.position_error = max_or_nan(out.position_error, e.norm() / wave.amplitude());
    }
  }
  out.surface_mode = g.first_mode(s.y.row(nb));
  // The share of the node velocities' power in the highest Fourier mode of a.
  const int top = na / 2;
  double high = 0, all = 0;
  const double k = 2.0 * std::numbers::pi * top / g.length_a();
  for (int j = 0; j <= nb; ++j) {
    std::complex<double> cu = 0, cv = 0;
    for (int i = 0; i < na; ++i) {
      const std::complex<double> e = std::exp(std::complex<double>(0.0, -k * g.a(i)));
      cu += u(j, i) * e, cv += v(j, i) * e;
      all += u(j, i) * u(j, i) + v(j, i) * v(j, i);
    }
    high += (std::norm(cu) + std::norm(cv)) / na * (na % 2 ? 2.0 : 1.0);
  }
  out.nyquist = all > 0 ? high / all : 0.0;
  return out;
}

void SpectralLabelSolver::observe(bool initial) {
  last_ = measure();
  if (initial) {
    ek0_ = last_.kinetic;
    phase_.start(last_.surface_mode);
  }
  // The drift of the step energy from that of the first step, over the steps of the first step's
  // length: the midpoint energy of a step depends on its length at O((omega dt)^2), so a step
  // shortened to land on an output or end time is not comparable (monitor.csv shows them all).
  if (steps_ == 1) e0_ = last_.step_energy, reference_dt_ = state_.dt_prev;
  if (steps_ >= 1 && std::abs(state_.dt_prev - reference_dt_) <= 1e-9 * reference_dt_)
    drift_max_ = max_or_nan(drift_max_, std::abs(last_.step_energy - e0_ - bottom_work_));
  jacobian_max_ = max_or_nan(jacobian_max_, last_.jacobian_error);
  pointwise_max_ = max_or_nan(pointwise_max_, last_.jacobian_pointwise);
  cauchy_max_ = max_or_nan(cauchy_max_, last_.cauchy_error);
  cauchy_drift_max_ = max_or_nan(cauchy_drift_max_, last_.cauchy_drift);
  weber_max_ = max_or_nan(weber_max_, last_.weber_error);
  distortion_max_ = max_or_nan(distortion_max_, last_.distortion);
  nyquist_max_ = max_or_nan(nyquist_max_, last_.nyquist);
  phase_.add(state_.t, last_.surface_mode);
}

Diagnostics SpectralLabelSolver::diagnostics() const {
  Diagnostics d;
  d.kinetic_energy = last_.kinetic;
  auto& v = d.values;
  v.emplace_back("potential_energy", last_.potential);
  const double e = steps_ > 0 ? last_.step_energy - e0_ - bottom_work_ : 0.0;
  v.emplace_back("energy_error", ek0_ > 0 ? e / ek0_ : e);
  v.emplace_back("bottom_work", ek0_ > 0 ? bottom_work_ / ek0_ : bottom_work_);
  v.emplace_back("jacobian_constraint_residual", last_.jacobian_error);
  v.emplace_back("jacobian_pointwise_error", last_.jacobian_pointwise);
  v.emplace_back("cauchy_invariant_error", last_.cauchy_error);
  v.emplace_back("cauchy_invariant_drift", last_.cauchy_drift);
  v.emplace_back("weber_invariant_error", last_.weber_error);
  v.emplace_back("position_error", last_.position_error);
  v.emplace_back("velocity_error", last_.velocity_error);
  v.emplace_back("nyquist_energy", last_.nyquist);
  v.emplace_back("distortion", last_.distortion);
  v.emplace_back("newton_iterations", step_->last_iterations());
  return d;
}

Field SpectralLabelSolver::pressure(const Field& x, const Field& y, const Field& ax,
                                    const Field& ay) const {
  // dp/db = -rho (X_b X_tt + Y_b (Y_tt + g)), p = 0 on the surface.
  const Field xb = grid_->db_nodes(x), yb = grid_->db_nodes(y).array() + 1.0;
  const Field dpdb = -rho_ * (xb.cwiseProduct(ax) + yb.cwiseProduct((ay.array() + g_).matrix()));
  return grid_->integrate_down(dpdb);
}

Field SpectralLabelSolver::pressure() const {
  // The acceleration at t, extrapolated linearly from the second differences at the last two
  // steps' starts (t - dt_prev and t - dt_prev - dt_older).
  const bool two = steps_ >= 2 && dt_older_ > 0;
  const double w = two ? state_.dt_prev / dt_older_ : 0.0;
  const Field ax = state_.ax + w * (state_.ax - ax_older_);
  const Field ay = state_.ay + w * (state_.ay - ay_older_);
  return pressure(state_.x, state_.y, ax, ay);
}

double SpectralLabelSolver::bottom_power() const {
  // At the step's start t0: X(t0), its acceleration (the step's second difference) and velocity.
  const SpectralState& s = state_;
  const double dt = s.dt_prev;
  const Field x0 = s.x - dt * s.vx, y0 = s.y - dt * s.vy;
  const Field u0 = s.vx - 0.5 * dt * s.ax, v0 = s.vy - 0.5 * dt * s.ay;
  const Field p = pressure(x0, y0, s.ax, s.ay);
  const Field xa = grid_->da_nodes(x0).array() + 1.0, ya = grid_->da_nodes(y0);
  // The work rate of the bottom line on the fluid: -int p u . n_out ds, n_out ds = (Y_a, -X_a) da.
  double power = 0.0;
  for (int i = 0; i < grid_->na(); ++i) {
    power += p(0, i) * (v0(0, i) * xa(0, i) - u0(0, i) * ya(0, i));
  }
  return power * grid_->length_a() / grid_->na();
}

double SpectralLabelSolver::node_jacobian_error() const {
  const SpectralGrid& g = *grid_;
  const Gerstner& wave = *flow_->wave();
  const Field xa = g.da_nodes(state_.x).array() + 1.0, xb = g.db_nodes(state_.x);
  const Field ya = g.da_nodes(state_.y), yb = g.db_nodes(state_.y).array() + 1.0;
  double worst = 0.0;
  for (int j = 0; j < g.rows(); ++j) {
    for (int i = 0; i < g.na(); ++i) {
      const double jac = xa(j, i) * yb(j, i) - xb(j, i) * ya(j, i);
      worst = max_or_nan(worst, std::abs(jac - wave.jacobian(g.b(j))));
    }
  }
  return worst;
}

Metrics SpectralLabelSolver::metrics() const {
  Metrics m;
  m["kinetic_energy"] = last_.kinetic;
  m["velocity_error_l2_native"] = last_.velocity_error;
  // J where the scheme imposes it (the dealiased product at the collocation rows) against J0: the
  // Newton tolerance, a residual. J from the node derivatives, as the fields hold it, against the
  // exact J0(b) at the nodes: the discretisation's error, which the constraint does not bound.
  m["jacobian_constraint_residual_max"] = jacobian_max_;
  m["jacobian_pointwise_error_max"] = pointwise_max_;
  m["jacobian_node_error"] = node_jacobian_error();
  m["distortion_max"] = distortion_max_;
  m["energy_drift"] = ek0_ > 0 ? drift_max_ / ek0_ : drift_max_;
  m["bottom_work"] = ek0_ > 0 ? bottom_work_ / ek0_ : bottom_work_;
  m["cauchy_invariant_error_max"] = cauchy_max_;
  m["cauchy_invariant_drift_max"] = cauchy_drift_max_;
  m["nyquist_energy_max"] = nyquist_max_;
  m["position_error_max"] = last_.position_error;
  m["weber_invariant_error_max"] = weber_max_;
  const Gerstner& wave = *flow_->wave();
  const double omega = phase_.omega();
  m["phase_speed_error_native"] = std::abs(omega / wave.omega() - 1.0);
  if (steps_ >= 2) {
    const Field p = pressure();
    double err = 0, norm = 0, spread = 0;
    for (int j = 0; j < grid_->rows(); ++j) {
      const double exact = wave.label_pressure(grid_->b(j));
      err += (p.row(j).array() - exact).square().sum();
      norm += grid_->na() * exact * exact;
      spread = max_or_nan(spread, p.row(j).maxCoeff() - p.row(j).minCoeff());
    }
    m["pressure_error_l2_native"] = norm > 0 ? std::sqrt(err / norm) : NAN;
    m["isobar_deviation_max"] = spread / (rho_ * g_ * wave.amplitude());
  }
  if (std::isfinite(distortion_time_)) m["distortion_time"] = distortion_time_;
  if (steps_ > 0) {
    m["newton_iterations_mean"] = static_cast<double>(step_->total_iterations()) / steps_;
    m["jacobian_factorizations"] = static_cast<double>(step_->factorizations());
  }
  return m;
}

std::optional<std::array<double, 2>> SpectralLabelSolver::locate(const Vec& x) const {
  const SpectralGrid& g = *grid_;
  const double la = g.length_a();
  // Guess: the nearest node (periodic in x), then Newton on the interpolant for the periodic
  // image xt of x nearest to that node.
  double best = INFINITY, a = 0, b = 0, xt = x[0];
  for (int j = 0; j < g.rows(); ++j) {
    for (int i = 0; i < g.na(); ++i) {
      const double xn = g.a(i) + state_.x(j, i), dx = std::remainder(x[0] - xn, la);
      const double d = std::hypot(dx, x[1] - g.b(j) - state_.y(j, i));
      if (d < best) best = d, a = g.a(i) + dx, b = g.b(j), xt = xn + dx;
    }
  }
  for (int it = 0; it < 30; ++it) {
    const auto px = g.evaluate(state_.x, a, b), py = g.evaluate(state_.y, a, b);
    const double fx = a + px.value - xt, fy = b + py.value - x[1];
    const double j11 = 1.0 + px.da, j12 = px.db, j21 = py.da, j22 = 1.0 + py.db;
    const double det = j11 * j22 - j12 * j21;
    if (!(std::abs(det) > 0)) return std::nullopt;
    const double da = (j22 * fx - j12 * fy) / det, db = (-j21 * fx + j11 * fy) / det;
    a -= da, b -= db;
    if (std::abs(da) + std::abs(db) < 1e-13 * la) break;
  }
  const double tol = 1e-9 * g.depth();
  if (!(b <= tol && b >= -g.depth() - tol)) return std::nullopt;
  return std::array<double, 2>{a, std::clamp(b, -g.depth(), 0.0)};
}

void SpectralLabelSolver::sample_velocity(std::span<const Vec> points, std::span<Vec> out) const {
  const Field u = state_.velocity_x(), v = state_.velocity_y();
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto ab = locate(points[p]);
    out[p] = ab ? Vec(grid_->evaluate(u, (*ab)[0], (*ab)[1]).value,
                      grid_->evaluate(v, (*ab)[0], (*ab)[1]).value, 0.0)
                : Vec(Vec::Constant(NAN));
  }
}

std::optional<double> SpectralLabelSolver::surface_elevation(double x) const {
  double a = x;
  for (int it = 0; it < 40; ++it) {
    const auto p = grid_->evaluate(state_.x, a, 0.0);
    const double step = (a + p.value - x) / (1.0 + p.da);
    a -= step;
    if (std::abs(step) < 1e-14 * grid_->length_a()) break;
  }
  return grid_->evaluate(state_.y, a, 0.0).value;
}

ResolutionInfo SpectralLabelSolver::resolution() const {
  ResolutionInfo r;
  r.cells = {grid_->na(), grid_->nb()};
  r.unknowns = grid_->node_count();
  r.h = grid_->spacing();
  r.unit = "label";
  return r;
}

void SpectralLabelSolver::write(Output& out) const {
  const SpectralGrid& g = *grid_;
  const int na = g.na(), rows = g.rows();
  const Field u = state_.velocity_x(), v = state_.velocity_y(), p = pressure();
  const Field xa = g.da_nodes(state_.x).array() + 1.0, xb = g.db_nodes(state_.x);
  const Field ya = g.da_nodes(state_.y), yb = g.db_nodes(state_.y).array() + 1.0;
  const Field ua = g.da_nodes(u), ub = g.db_nodes(u), va = g.da_nodes(v), vb = g.db_nodes(v);
  std::vector<double> xyz, velocity, pressure, jacobian, vorticity, distortion;
  // The periodic seam column (i = na) repeats column 0 one period on.
  for (int j = 0; j < rows; ++j) {
    for (int c = 0; c <= na; ++c) {
      const int i = c % na;
      const double a = g.a(0) + g.length_a() * c / na;
      xyz.insert(xyz.end(), {a + state_.x(j, i), g.b(j) + state_.y(j, i), 0.0});
      velocity.insert(velocity.end(), {u(j, i), v(j, i), 0.0});
      pressure.push_back(p(j, i));
      const double jac = xa(j, i) * yb(j, i) - xb(j, i) * ya(j, i);
      jacobian.push_back(jac);
      vorticity.push_back(
          (va(j, i) * yb(j, i) - vb(j, i) * ya(j, i) - xa(j, i) * ub(j, i) + xb(j, i) * ua(j, i)) /
          jac);
      distortion.push_back(condition_number(xa(j, i), xb(j, i), ya(j, i), yb(j, i)));
    }
  }
  const Block nodes{{na + 1, rows, 1}, {0, 0, 0}, {na + 1, rows, 1}};
  const FieldView fields[] = {{"velocity", Centering::node, 3, velocity},
                              {"pressure", Centering::node, 1, pressure},
                              {"jacobian", Centering::node, 1, jacobian},
                              {"vorticity", Centering::node, 1, vorticity},
                              {"distortion", Centering::node, 1, distortion}};
  out.curvilinear("labels", nodes, xyz, fields);
}

void SpectralLabelSolver::save(Checkpoint& c) const {
  c.write("lagrangian/time", state_.t);
  c.write("lagrangian/dt_prev", state_.dt_prev);
  c.write("lagrangian/dt_older", dt_older_);
  c.write("lagrangian/steps", steps_);
  const std::pair<const char*, const Field*> arrays[] = {
      {"x", &state_.x},   {"y", &state_.y},   {"vx", &state_.vx},       {"vy", &state_.vy},
      {"ax", &state_.ax}, {"ay", &state_.ay}, {"ax_older", &ax_older_}, {"ay_older", &ay_older_}};
  for (const auto& [name, f] : arrays)
    c.write(fmt::format("lagrangian/spectral/{}", name), values(*f));
  c.write("lagrangian/monitor/fit", phase_.sums());
  c.write("lagrangian/monitor/scalars",
          std::vector<double>{e0_, ek0_, drift_max_, jacobian_max_, pointwise_max_, cauchy_max_,
                              cauchy_drift_max_, weber_max_, distortion_max_, nyquist_max_,
                              phase_.phase(), phase_.raw(), reference_dt_, bottom_work_});
  step_->save(c, "lagrangian/spectral/newton");
}

void SpectralLabelSolver::load(const Checkpoint& c) {
  const int rows = grid_->rows(), na = grid_->na();
  state_.t = c.number("lagrangian/time");
  state_.dt_prev = c.number("lagrangian/dt_prev");
  dt_older_ = c.number("lagrangian/dt_older");
  steps_ = c.integer("lagrangian/steps");
  const std::pair<const char*, Field*> arrays[] = {
      {"x", &state_.x},   {"y", &state_.y},   {"vx", &state_.vx},       {"vy", &state_.vy},
      {"ax", &state_.ax}, {"ay", &state_.ay}, {"ax_older", &ax_older_}, {"ay_older", &ay_older_}};
  for (const auto& [name, f] : arrays)
    *f = field(c.array(fmt::format("lagrangian/spectral/{}", name)), rows, na);
  const auto s = c.array("lagrangian/monitor/scalars");
  e0_ = s[0], ek0_ = s[1], drift_max_ = s[2], jacobian_max_ = s[3], pointwise_max_ = s[4];
  cauchy_max_ = s[5], cauchy_drift_max_ = s[6], weber_max_ = s[7], distortion_max_ = s[8];
  nyquist_max_ = s[9], reference_dt_ = s[12];
  phase_.restore(c.array("lagrangian/monitor/fit"), s[10], s[11]);
  bottom_work_ = s[13];
  if (c.has("lagrangian/spectral/newton/scalars")) step_->load(c, "lagrangian/spectral/newton");
  last_ = measure();
}

}  // namespace parallax::lagrangian
