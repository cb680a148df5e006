#include "core/analytic/taylor_green.h"

#include <cmath>
#include <numbers>

namespace parallax {

TaylorGreen::TaylorGreen(double velocity, double wavelength, double viscosity, double density,
                         Vec origin)
    : u0_(velocity),
      k_(2.0 * std::numbers::pi / wavelength),
      nu_(viscosity),
      rho_(density),
      origin_(origin) {}

TaylorGreen TaylorGreen::from_scene(const Scene& scene) {
  const auto& tg = std::get<TaylorGreenState>(scene.initial);
  return TaylorGreen(tg.velocity, tg.wavelength, scene.fluid.viscosity.value_or(0.0),
                     scene.fluid.density, scene.domain.lo);
}

double TaylorGreen::decay(double t) const {
  return std::exp(-2.0 * nu_ * k_ * k_ * t);
}

Vec TaylorGreen::velocity(const Vec& x, double t) const {
  const double kx = k_ * (x[0] - origin_[0]), ky = k_ * (x[1] - origin_[1]);
  const double f = u0_ * decay(t);
  return Vec(-f * std::cos(kx) * std::sin(ky), f * std::sin(kx) * std::cos(ky), 0.0);
}

double TaylorGreen::pressure(const Vec& x, double t) const {
  const double kx = k_ * (x[0] - origin_[0]), ky = k_ * (x[1] - origin_[1]);
  const double f = decay(t);
  return -0.25 * rho_ * u0_ * u0_ * (std::cos(2.0 * kx) + std::cos(2.0 * ky)) * f * f;
}

double TaylorGreen::kinetic_energy(double area, double t) const {
  const double f = decay(t);
  return 0.25 * rho_ * u0_ * u0_ * area * f * f;
}

Vec taylor_green_3d_velocity(const TaylorGreen3DState& s, const Domain& d, const Vec& x) {
  const double k = 2.0 * std::numbers::pi / s.wavelength;
  const double kx = k * (x[0] - d.lo[0]), ky = k * (x[1] - d.lo[1]), kz = k * (x[2] - d.lo[2]);
  const double cz = s.velocity * std::cos(kz);
  return Vec(std::sin(kx) * std::cos(ky) * cz, -std::cos(kx) * std::sin(ky) * cz, 0.0);
}

double taylor_green_3d_pressure(const TaylorGreen3DState& s, const Domain& d, double density,
                                const Vec& x) {
  const double k2 = 4.0 * std::numbers::pi / s.wavelength;
  const double x2 = k2 * (x[0] - d.lo[0]), y2 = k2 * (x[1] - d.lo[1]), z2 = k2 * (x[2] - d.lo[2]);
  return density * s.velocity * s.velocity / 16.0 * (std::cos(x2) + std::cos(y2)) *
         (std::cos(z2) + 2.0);
}

}  // namespace parallax
