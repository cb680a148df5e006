#include "sph/body_forces.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/scales.h"

namespace parallax::sph {

BodyForces::BodyForces(const Scene& scene, const Settings& settings, const Body& body)
    : scene_(scene), settings_(settings), body_(body) {
  // An even count: theta = 0 and pi are points (the back and the front).
  count_ = 2 * std::max(8, static_cast<int>(std::lround(M_PI * body.radius / settings.dx)));
  const double u = coefficient_velocity(scene);
  coefficient_ = 2.0 / (settings.rho0 * u * u * coefficient_length(scene));
  const double step = 0.25 * settings.dx, start = body.center[0] + body.radius;
  const int n = static_cast<int>(std::ceil(10.0 * body.radius / step));
  for (int k = 0; k < n; ++k) {
    wake_points_.push_back(Vec(start + (k + 2) * step, body.center[1], body.center[2]));
  }
  wake_sum_.assign(wake_points_.size(), 0.0);
}

ForceRecord BodyForces::measure(const System& s, const Interactions& interactions) const {
  const double s1 = 1.5 * settings_.dx, s2 = 3.0 * settings_.dx, r = body_.radius;
  std::vector<Vec> points(2 * count_);
  for (int k = 0; k < count_; ++k) {
    const double theta = 2.0 * M_PI * k / count_;
    const Vec n(std::cos(theta), std::sin(theta), 0.0);
    points[2 * k] = body_.center + (r + s1) * n;
    points[2 * k + 1] = body_.center + (r + s2) * n;
  }
  std::vector<PointState> state(points.size());
  interactions.fluid_state_at(s, points, state);
  const double mu = settings_.nu * settings_.rho0, ds = 2.0 * M_PI * r / count_;
  Vec f = Vec::Zero();
  double p_back = NAN, p_front = NAN;
  for (int k = 0; k < count_; ++k) {
    const double theta = 2.0 * M_PI * k / count_;
    const Vec n(std::cos(theta), std::sin(theta), 0.0), t(-std::sin(theta), std::cos(theta), 0.0);
    const PointState &a = state[2 * k], &b = state[2 * k + 1];
    const double p_wall = a.p + (a.p - b.p) * s1 / (s2 - s1);
    const double u1 = a.u.dot(t), u2 = b.u.dot(t);
    const double shear = mu * (u1 * s2 * s2 - u2 * s1 * s1) / (s1 * s2 * (s2 - s1));
    f += (-p_wall * n + shear * t) * ds;
    if (k == 0) p_back = p_wall;
    if (2 * k == count_) p_front = p_wall;
  }
  ForceRecord rec;
  rec.t = s.time;
  rec.drag = coefficient_ * s.body_force[0];
  rec.lift = coefficient_ * s.body_force[1];
  rec.drag_surface = coefficient_ * f[0];
  rec.lift_surface = coefficient_ * f[1];
  rec.pressure_difference = p_front - p_back;
  return rec;
}

void BodyForces::sample_wake(const System& s, const Interactions& interactions) {
  std::vector<PointState> state(wake_points_.size());
  interactions.fluid_state_at(s, wake_points_, state);
  for (std::size_t k = 0; k < state.size(); ++k) wake_sum_[k] += state[k].u[0];
  ++wake_samples_;
}

double BodyForces::recirculation_length() const {
  if (wake_samples_ == 0) return NAN;
  const std::size_t n = wake_points_.size();
  std::size_t lowest = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(wake_sum_[k])) return NAN;
    if (wake_sum_[k] < wake_sum_[lowest]) lowest = k;
  }
  if (wake_sum_[lowest] >= 0.0) return 0.0;
  for (std::size_t k = lowest + 1; k < n; ++k) {
    const double a = wake_sum_[k - 1], b = wake_sum_[k];
    if (b >= 0.0) {
      const double x =
          wake_points_[k - 1][0] + (wake_points_[k][0] - wake_points_[k - 1][0]) * a / (a - b);
      return x - (body_.center[0] + body_.radius);
    }
  }
  return NAN;
}

void BodyForces::save(Checkpoint& c) const {
  std::vector<double> v = wake_sum_;
  v.push_back(static_cast<double>(wake_samples_));
  c.write("sph/wake_mean", std::span<const double>(v));
}

void BodyForces::load(const Checkpoint& c) {
  std::vector<double> v = c.array("sph/wake_mean");
  wake_samples_ = std::lround(v.back());
  v.pop_back();
  wake_sum_ = v;
}

void check_no_crossing(const Scene& scene, const System& s) {
  const FluidParticles& f = s.fluid;
  const double dx = s.settings.dx;
  for (const Body& b : scene.bodies) {
    const double inner = b.radius - 0.5 * dx, inner2 = inner * inner;
    const double cx = b.center[0], cy = b.center[1];
    const double *x = f.x[0].data(), *y = f.x[1].data();
    const long n = f.size();
    long crossed = 0;
    long first = -1;
#pragma omp parallel for schedule(static) reduction(+ : crossed) if (n >= parallel_from)
    for (long i = 0; i < n; ++i) {
      const double ddx = x[i] - cx, ddy = y[i] - cy;
      crossed += ddx * ddx + ddy * ddy < inner2 ? 1 : 0;
    }
    if (crossed == 0) continue;
    for (long i = 0; i < n && first < 0; ++i) {
      const double ddx = x[i] - cx, ddy = y[i] - cy;
      if (ddx * ddx + ddy * ddy < inner2) first = i;
    }
    throw SolverUnstable(fmt::format(
        "t = {:.6g} s: {} fluid particle(s) crossed into body '{}' (closer than R - dx/2 = "
        "{:.4g} m to its centre; the first at ({:.4g}, {:.4g}) m): the boundary particles "
        "did not hold them",
        s.time, crossed, b.name, inner, x[first], y[first]));
  }
}

}  // namespace parallax::sph
