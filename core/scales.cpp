#include "core/scales.h"

#include <cmath>
#include <numbers>

namespace parallax {

namespace {

double boundary_speed(const Domain& d) {
  double u = 0.0;
  for (int s = 0; s < 2 * d.dim; ++s) {
    const Boundary& b = d.sides[s];
    if (b.moving()) u = std::max(u, b.wall_velocity.norm());
    if (b.kind == BoundaryKind::inflow) u = std::max(u, b.inflow_velocity);
  }
  return u;
}

double fluid_height(const Scene& s) {
  if (const auto* h = s.initial_as<HydrostaticState>()) return h->depth;
  if (const auto* c = s.initial_as<ColumnState>()) return c->hi[1] - c->lo[1];
  return s.domain.length(1);
}

}  // namespace

double velocity_scale(const Scene& s) {
  if (const auto* tg = s.initial_as<TaylorGreenState>()) return tg->velocity;
  if (const auto* tg = s.initial_as<TaylorGreen3DState>()) return tg->velocity;
  if (const auto* t = s.initial_as<TurbulenceState>()) return std::sqrt(2.0 * t->energy);
  if (const auto* l = s.initial_as<ShearLayerState>()) return l->velocity;
  if (const auto* w = s.initial_as<GerstnerState>()) {
    const double k = 2.0 * std::numbers::pi / w->wavelength;
    return std::sqrt(s.gravity->norm() * k) * w->steepness / k;
  }
  if (const auto* w = s.initial_as<StandingWaveState>()) {
    return w->amplitude * std::sqrt(s.gravity->norm() * 2.0 * std::numbers::pi / w->wavelength);
  }
  // A drop at rest: the capillary speed sigma / mu of the liquid, else sqrt(sigma / (rho R)).
  if (const auto* drop = s.initial_as<DropState>(); drop && s.fluid.surface_tension) {
    const double sigma = *s.fluid.surface_tension;
    return s.fluid.viscous() ? sigma / (s.fluid.density * *s.fluid.viscosity)
                             : std::sqrt(sigma / (s.fluid.density * drop->radius));
  }
  if (s.initial_as<PoiseuilleState>()) {
    const double h = s.domain.length(1);
    return std::abs((*s.body_force)[0]) * h * h / (8.0 * *s.fluid.viscosity);
  }
  const double u = boundary_speed(s.domain);
  if (u > 0.0) return u;
  if (s.gravity) return std::sqrt(s.gravity->norm() * fluid_height(s));
  return 1.0;
}

double length_scale(const Scene& s) {
  if (const auto* tg = s.initial_as<TaylorGreenState>()) return tg->wavelength;
  // Brachet's L = 1 / k, so that Re = U L / nu is the 1600 of the standard case.
  if (const auto* tg = s.initial_as<TaylorGreen3DState>())
    return tg->wavelength / (2.0 * std::numbers::pi);
  if (const auto* t = s.initial_as<TurbulenceState>())
    return 2.0 * std::numbers::pi / t->peak_wavenumber;
  if (s.initial_as<ShearLayerState>()) return s.domain.length(0);
  if (const auto* w = s.initial_as<GerstnerState>()) return w->wavelength;
  if (const auto* w = s.initial_as<StandingWaveState>()) return w->wavelength;
  if (const auto* drop = s.initial_as<DropState>()) return 2.0 * drop->radius;
  if (!s.bodies.empty()) return 2.0 * s.bodies.front().radius;
  if (s.initial_as<HydrostaticState>() || s.initial_as<ColumnState>()) return fluid_height(s);
  for (int s_ = 0; s_ < 2 * s.domain.dim; ++s_) {
    if (s.domain.sides[s_].moving())
      return s.domain.length(side_axis(static_cast<Side>(s_)) == 0 ? 1 : 0);
  }
  return s.domain.length(1);
}

double coefficient_velocity(const Scene& s) {
  if (s.reference.velocity) return *s.reference.velocity;
  for (int side = 0; side < 2 * s.domain.dim; ++side) {
    const Boundary& b = s.domain.sides[side];
    if (b.kind != BoundaryKind::inflow || b.profile == InflowProfile::exact) continue;
    double mean = b.inflow_velocity;
    if (b.profile == InflowProfile::parabolic) {
      for (int a = 1; a < s.domain.dim; ++a) mean *= 2.0 / 3.0;
    }
    return mean;
  }
  return velocity_scale(s);
}

double coefficient_length(const Scene& s) {
  if (s.reference.length) return *s.reference.length;
  return length_scale(s);
}

double fluid_volume(const Scene& s) {
  const Domain& d = s.domain;
  double v = 1.0;
  if (const auto* c = s.initial_as<ColumnState>()) {
    for (int a = 0; a < d.dim; ++a) v *= c->hi[a] - c->lo[a];
    return v;
  }
  for (int a = 0; a < d.dim; ++a) v *= a == 1 ? fluid_height(s) : d.length(a);
  return v;
}

double energy_scale(const Scene& s) {
  const double u = velocity_scale(s), v = fluid_volume(s), rho = s.fluid.density;
  double e = 0.5 * rho * u * u * v;
  if (s.gravity) e += rho * s.gravity->norm() * fluid_height(s) * v;
  return e;
}

}  // namespace parallax
