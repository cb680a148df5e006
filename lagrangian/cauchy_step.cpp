#include "lagrangian/cauchy_step.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/checkpoint.h"
#include "core/errors.h"

namespace parallax::lagrangian {

namespace {

// Row-major flattening (n = j na + i) of node and cell fields.
Eigen::VectorXd flat(const Field& f) {
  Eigen::VectorXd v(f.size());
  for (int j = 0; j < f.rows(); ++j) v.segment(j * f.cols(), f.cols()) = f.row(j).transpose();
  return v;
}

Field unflat(const Eigen::VectorXd& v, long offset, int rows, int cols) {
  Field f(rows, cols);
  for (int j = 0; j < rows; ++j) f.row(j) = v.segment(offset + j * cols, cols).transpose();
  return f;
}

}  // namespace

CauchyStep::CauchyStep(const SpectralGrid& grid, double g,
                       std::function<Eigen::RowVectorXd(double)> bottom, CauchyStepOptions o)
    : grid_(grid), g_(g), bottom_(std::move(bottom)), o_(o) {}

Eigen::VectorXd CauchyStep::jacobian(const SpectralGrid::Gradient& g) const {
  return flat(grid_.product(g.xa, g.yb) - grid_.product(g.xb, g.ya));
}

Eigen::VectorXd CauchyStep::cauchy(const SpectralGrid::Gradient& g0, const Field& u,
                                   const Field& v) const {
  // u_a X_b - u_b X_a + v_a Y_b - v_b Y_a, X at the step's start: the midpoint value.
  const SpectralGrid& g = grid_;
  const Field w = g.product(g.da_cells(u), g0.xb) - g.product(g.db_cells(u), g0.xa) +
                  g.product(g.da_cells(v), g0.yb) - g.product(g.db_cells(v), g0.ya);
  return flat(w);
}

void CauchyStep::start(const SpectralState& s) {
  const SpectralGrid::Gradient g = grid_.gradient(s.x, s.y);
  j0_ = jacobian(g);
  // The invariant of the velocity at t = 0 (the bilinear form is linear in u).
  omega0_ = cauchy(g, s.vx, s.vy);
  const double u = std::max(s.vx.lpNorm<Eigen::Infinity>(), s.vy.lpNorm<Eigen::Infinity>());
  omega_scale_ = omega0_.lpNorm<Eigen::Infinity>() + u / grid_.length_a();
  factored_ = false;
}

Eigen::VectorXd CauchyStep::residual(const SpectralState& s, const SpectralGrid::Gradient& g0,
                                     const Field& x1, const Field& y1, double dt, double t1) const {
  const long nc = grid_.cell_count();
  const int na = grid_.na(), nb = grid_.nb();
  Eigen::VectorXd r(2 * grid_.node_count());
  r.segment(0, nc) = jacobian(grid_.gradient(x1, y1)) - j0_;
  r.segment(nc, nc) = cauchy(g0, (x1 - s.x) / dt, (y1 - s.y) / dt) - omega0_;
  const double c = 2.0 / (dt + s.dt_prev);
  const Eigen::RowVectorXd ax = c * ((x1.row(nb) - s.x.row(nb)) / dt - s.vx.row(nb));
  const Eigen::RowVectorXd ay = c * ((y1.row(nb) - s.y.row(nb)) / dt - s.vy.row(nb));
  const auto [xa, ya] = surface_tangent(s);
  const Field tangential = grid_.product(ax, xa) + grid_.product((ay.array() + g_).matrix(), ya);
  r.segment(2 * nc, na) = tangential.transpose();
  r.segment(2 * nc + na, na) = (y1.row(0) - bottom_(t1)).transpose();
  return r;
}

std::pair<Eigen::RowVectorXd, Eigen::RowVectorXd> CauchyStep::surface_tangent(
    const SpectralState& s) const {
  const int nb = grid_.nb();
  const Eigen::MatrixXd& fa = grid_.fourier_derivative();
  Eigen::RowVectorXd xa = s.x.row(nb) * fa.transpose(), ya = s.y.row(nb) * fa.transpose();
  xa.array() += 1.0;
  return {xa, ya};
}

void CauchyStep::factor(const SpectralState& s, const SpectralGrid::Gradient& g0, const Field& x1,
                        const Field& y1, double dt) {
  const long nc = grid_.cell_count(), nn = grid_.node_count();
  const int na = grid_.na(), nb = grid_.nb();
  const Eigen::MatrixXd& da = grid_.da_matrix();
  const Eigen::MatrixXd& db = grid_.db_matrix();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(2 * nn, 2 * nn);
  // d J / d(x, y) at the iterate.
  const SpectralGrid::Gradient g1 = grid_.gradient(x1, y1);
  const SpectralGrid& g = grid_;
  k.block(0, 0, nc, nn) = g.times(g1.yb, da) - g.times(g1.ya, db);
  k.block(0, nn, nc, nn) = g.times(g1.xa, db) - g.times(g1.xb, da);
  // d (J w) / d(x, y): linear, with the gradient at the step's start, over dt.
  k.block(nc, 0, nc, nn) = (g.times(g0.xb, da) - g.times(g0.xa, db)) / dt;
  k.block(nc, nn, nc, nn) = (g.times(g0.yb, da) - g.times(g0.ya, db)) / dt;
  const double c = 2.0 / (dt * (dt + s.dt_prev));
  const auto [xa, ya] = surface_tangent(s);
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(na, na);
  k.block(2 * nc, nb * na, na, na) = c * g.times(Field(xa), eye);
  k.block(2 * nc, nn + nb * na, na, na) = c * g.times(Field(ya), eye);
  for (int i = 0; i < na; ++i) k(2 * nc + na + i, nn + i) = 1.0;
  jacobian_ = std::move(k);
  lu_.compute(jacobian_);
  factored_ = true;
  factored_dt_ = dt, factored_dt_prev_ = s.dt_prev;
  ++factorizations_;
}

void CauchyStep::step(SpectralState& s, double dt) {
  const long nn = grid_.node_count();
  const int na = grid_.na(), rows = grid_.rows();
  const double t1 = s.t + dt;
  // Guess: the last velocity advanced by the last acceleration.
  const double lead = 0.5 * (dt + s.dt_prev);
  const Field gx = s.x + dt * (s.vx + lead * s.ax), gy = s.y + dt * (s.vy + lead * s.ay);
  const SpectralGrid::Gradient g0 = grid_.gradient(s.x, s.y);
  Field x1 = gx, y1 = gy;
  // Converged when every block of the residual is within the tolerance of its scale: J (1), the
  // invariant (its size), the surface momentum (g) and the bottom line (the label period); or
  // when the update reaches round-off.
  const long nc = grid_.cell_count();
  const double tol = o_.tolerance, floor = 1e-14 * grid_.length_a();
  std::array<double, 4> res{};
  // Newton from the guess: `full` refactors at every iterate; otherwise the LU of an earlier
  // Jacobian is kept while the iteration contracts fast. Returns the iterations, or -1 when the
  // iteration does not converge within `limit` or diverges (modified Newton only).
  auto newton = [&](bool full, int limit) {
    double previous = INFINITY;
    for (int it = 0;; ++it) {
      const Eigen::VectorXd r = residual(s, g0, x1, y1, dt, t1);
      if (!r.allFinite()) return -1;
      res = {r.segment(0, nc).lpNorm<Eigen::Infinity>(),
             r.segment(nc, nc).lpNorm<Eigen::Infinity>() / omega_scale_,
             r.segment(2 * nc, na).lpNorm<Eigen::Infinity>() / g_,
             r.segment(2 * nc + na, na).lpNorm<Eigen::Infinity>() / grid_.length_a()};
      if (*std::max_element(res.begin(), res.end()) <= tol || previous <= floor) return it + 1;
      if (it >= limit) return -1;
      if (full) factor(s, g0, x1, y1, dt);
      const Eigen::VectorXd d = lu_.solve(r);
      const double size = d.lpNorm<Eigen::Infinity>();
      if (!full && size > previous) return -1;
      x1 -= unflat(d, 0, rows, na);
      y1 -= unflat(d, nn, rows, na);
      // Refactor at the current iterate when the modified iteration contracts slowly.
      if (!full && size > 0.1 * previous) factor(s, g0, x1, y1, dt);
      previous = size;
    }
  };
  if (!factored_ || factored_dt_ != dt || factored_dt_prev_ != s.dt_prev) factor(s, g0, x1, y1, dt);
  int it = newton(false, 12);
  if (it < 0) {
    x1 = gx, y1 = gy;
    const int full = newton(true, o_.max_iterations);
    if (full < 0) {
      throw SolverFailure(fmt::format(
          "the vorticity scheme's Newton iteration did not converge in {} iterations at t = {:.6g} "
          "s (residuals: J {:.3g}, invariant {:.3g}, surface {:.3g}; option max_iterations): "
          "the label map is near breaking or dt is too large",
          o_.max_iterations, s.t, res[0], res[1], res[2]));
    }
    it = 12 + full;
  }
  last_iterations_ = it;
  total_iterations_ += last_iterations_;
  const double c = 2.0 / (dt + s.dt_prev);
  const Field vx = (x1 - s.x) / dt, vy = (y1 - s.y) / dt;
  s.ax = c * (vx - s.vx), s.ay = c * (vy - s.vy);
  s.vx = vx, s.vy = vy;
  s.x = std::move(x1), s.y = std::move(y1);
  s.t = t1, s.dt_prev = dt;
}

void CauchyStep::save(Checkpoint& c, const std::string& prefix) const {
  c.write(prefix + "/scalars",
          std::vector<double>{factored_ ? 1.0 : 0.0, factored_dt_, factored_dt_prev_,
                              static_cast<double>(last_iterations_),
                              static_cast<double>(total_iterations_),
                              static_cast<double>(factorizations_)});
  if (factored_)
    c.write(prefix + "/jacobian", std::span<const double>(jacobian_.data(), jacobian_.size()));
}

void CauchyStep::load(const Checkpoint& c, const std::string& prefix) {
  const std::vector<double> s = c.array(prefix + "/scalars");
  if (s.size() != 6) throw std::runtime_error(prefix + "/scalars: expected 6 values");
  factored_ = s[0] != 0.0;
  factored_dt_ = s[1], factored_dt_prev_ = s[2];
  last_iterations_ = static_cast<int>(s[3]);
  total_iterations_ = std::lround(s[4]), factorizations_ = std::lround(s[5]);
  if (!factored_) return;
  const long n = 2 * grid_.node_count();
  const std::vector<double> k = c.array(prefix + "/jacobian");
  if (static_cast<long>(k.size()) != n * n)
    throw std::runtime_error(
        fmt::format("{}/jacobian: {} values, expected {}", prefix, k.size(), n * n));
  jacobian_ = Eigen::Map<const Eigen::MatrixXd>(k.data(), n, n);
  lu_.compute(jacobian_);  // the same matrix, the same LU: not counted as a factorization
}

}  // namespace parallax::lagrangian
