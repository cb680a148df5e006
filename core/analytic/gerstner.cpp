#include "core/analytic/gerstner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace parallax {

Gerstner::Gerstner(double wavelength, double steepness, double gravity, double density,
                   double x_origin)
    : k_(2.0 * std::numbers::pi / wavelength),
      amp_(steepness / k_),
      omega_(std::sqrt(gravity * k_)),
      g_(gravity),
      rho_(density),
      x0_(x_origin) {
  if (steepness >= 1.0) throw std::invalid_argument("Gerstner wave: kA must be below 1");
}

Gerstner Gerstner::from_scene(const Scene& scene) {
  const auto& w = std::get<GerstnerState>(scene.initial);
  return Gerstner(w.wavelength, w.steepness, scene.gravity->norm(), scene.fluid.density,
                  scene.domain.lo[0]);
}

double Gerstner::period() const {
  return 2.0 * std::numbers::pi / omega_;
}

Vec Gerstner::position(double a, double b, double t) const {
  const double th = k_ * (a - x0_) - omega_ * t, r = orbit_radius(b);
  return Vec(a - r * std::sin(th), b + r * std::cos(th), 0.0);
}

Vec Gerstner::label_velocity(double a, double b, double t) const {
  const double th = k_ * (a - x0_) - omega_ * t, r = orbit_radius(b);
  return Vec(omega_ * r * std::cos(th), omega_ * r * std::sin(th), 0.0);
}

Vec Gerstner::label_acceleration(double a, double b, double t) const {
  const double th = k_ * (a - x0_) - omega_ * t, r = orbit_radius(b);
  return Vec(omega_ * omega_ * r * std::sin(th), -omega_ * omega_ * r * std::cos(th), 0.0);
}

double Gerstner::kinetic_energy(double width, double bottom) const {
  const double s = k_ * amp_, u = omega_ * amp_;
  const double e2 = -std::expm1(2.0 * k_ * bottom), e4 = -std::expm1(4.0 * k_ * bottom);
  return 0.5 * rho_ * width * u * u * (e2 / (2.0 * k_) - s * s * e4 / (4.0 * k_));
}

double Gerstner::jacobian(double b) const {
  const double s = k_ * amp_;
  return 1.0 - s * s * std::exp(2.0 * k_ * b);
}

double Gerstner::cauchy_invariant(double b) const {
  const double s = k_ * amp_;
  return 2.0 * omega_ * s * s * std::exp(2.0 * k_ * b);
}

double Gerstner::vorticity(double b) const {
  return cauchy_invariant(b) / jacobian(b);
}

double Gerstner::label_pressure(double b) const {
  return -rho_ * g_ * b + 0.5 * rho_ * g_ * k_ * amp_ * amp_ * (std::exp(2.0 * k_ * b) - 1.0);
}

double Gerstner::weber_w(double b) const {
  return -omega_ * k_ * amp_ * amp_ * std::exp(2.0 * k_ * b);
}

double Gerstner::relabel(double b) const {
  return b - 0.5 * k_ * amp_ * amp_ * (std::exp(2.0 * k_ * b) - 1.0);
}

double Gerstner::unrelabel(double b_tilde) const {
  double b = b_tilde;  // d(relabel)/db = J(b) in (0, 1]: Newton converges monotonically
  for (int it = 0; it < 100; ++it) {
    const double step = (relabel(b) - b_tilde) / jacobian(b);
    b -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(b))) break;
  }
  return b;
}

std::array<double, 2> Gerstner::labels_at(const Vec& x, double t) const {
  double a = x[0], b = x[1];
  for (int it = 0; it < 100; ++it) {
    const double th = k_ * (a - x0_) - omega_ * t, r = orbit_radius(b);
    const double c = k_ * r * std::cos(th), s = k_ * r * std::sin(th);
    const double fx = a - r * std::sin(th) - x[0], fy = b + r * std::cos(th) - x[1];
    // d(X, Y)/d(a, b) = [[1 - c, -s], [-s, 1 + c]], determinant J = 1 - (kr)^2.
    const double det = 1.0 - c * c - s * s;
    double da = ((1.0 + c) * fx + s * fy) / det, db = (s * fx + (1.0 - c) * fy) / det;
    // Labels above the surface have no physical meaning but keep Newton inside b < 1/k log(1/kA).
    const double limit = 0.5 / k_;
    db = std::clamp(db, -limit, limit);
    a -= da;
    b -= db;
    if (std::abs(da) + std::abs(db) < 1e-14 * (1.0 + std::abs(a) + std::abs(b))) break;
  }
  return {a, b};
}

Vec Gerstner::velocity(const Vec& x, double t) const {
  const auto [a, b] = labels_at(x, t);
  return label_velocity(a, b, t);
}

double Gerstner::pressure(const Vec& x, double t) const {
  return label_pressure(labels_at(x, t)[1]);
}

bool Gerstner::in_fluid(const Vec& x, double t) const {
  return labels_at(x, t)[1] <= 0.0;
}

double Gerstner::surface_elevation(double x, double t) const {
  double a = x;  // solve X(a, 0, t) = x; dX/da = 1 - kA cos theta > 0
  for (int it = 0; it < 100; ++it) {
    const double th = k_ * (a - x0_) - omega_ * t;
    const double step = (a - amp_ * std::sin(th) - x) / (1.0 - k_ * amp_ * std::cos(th));
    a -= step;
    if (std::abs(step) < 1e-15 * (1.0 + std::abs(a))) break;
  }
  return position(a, 0.0, t)[1];
}

double Gerstner::mean_current(double y, double t, int samples) const {
  const double wavelength = 2.0 * std::numbers::pi / k_;
  double sum = 0.0;
  for (int i = 0; i < samples; ++i) {
    sum += velocity(Vec(x0_ + wavelength * (i + 0.5) / samples, y, 0.0), t)[0];
  }
  return sum / samples;
}

}  // namespace parallax
