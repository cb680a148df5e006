// The physical quantities of a scene, for its Buckingham pi analysis (units.h).
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene.h"
#include "core/units.h"

namespace parallax {

namespace {

class QuantityList {
 public:
  // A symbol already present keeps its first meaning: later rules only fill what is missing.
  void add(const std::string& symbol, const std::string& meaning, Dimension dim, double value) {
    if (has(symbol)) return;
    list_.push_back({symbol, meaning, dim, value});
  }
  bool has(const std::string& symbol) const {
    for (const auto& q : list_) {
      if (q.symbol == symbol) return true;
    }
    return false;
  }
  std::vector<Quantity> take() { return std::move(list_); }

 private:
  std::vector<Quantity> list_;
};

// A zero gravity vector is no gravity: g would otherwise put zeros and infinities into the groups.
std::optional<double> gravity_magnitude(const Scene& s) {
  if (!s.gravity || s.gravity->norm() <= 0.0) return std::nullopt;
  return s.gravity->norm();
}

// The first axis other than `axis`: the direction across a channel whose flow runs along `axis`.
int across_axis(int axis) {
  return axis == 0 ? 1 : 0;
}

bool side_in_domain(const Domain& d, Side s) {
  return side_axis(s) < d.dim;
}

// The tangential axis a moving wall drags the fluid along: its largest velocity component.
int drag_axis(const Boundary& wall, Side s, int dim) {
  int best = across_axis(side_axis(s));
  for (int a = 0; a < dim; ++a) {
    if (a == side_axis(s)) continue;
    if (std::abs(wall.wall_velocity[a]) > std::abs(wall.wall_velocity[best])) best = a;
  }
  return best;
}

double mean_inflow_speed(const Boundary& b) {
  // The mean of a plane parabolic profile is two thirds of its peak.
  return b.profile == InflowProfile::parabolic ? 2.0 / 3.0 * b.inflow_velocity : b.inflow_velocity;
}

// A fluid at rest is driven by its boundaries: a lid (cavity) or an inflow (channel).
void add_boundary_scales(const Scene& s, QuantityList& q) {
  const Domain& d = s.domain;
  for (Side side : all_sides) {
    const Boundary& b = d.side(side);
    if (!side_in_domain(d, side) || !b.moving()) continue;
    q.add("U", "wall (lid) velocity", dim::velocity, b.wall_velocity.norm());
    q.add("L", "box length along the moving wall", dim::length,
          d.length(drag_axis(b, side, d.dim)));
    return;
  }
  for (Side side : all_sides) {
    const Boundary& b = d.side(side);
    if (!side_in_domain(d, side) || b.kind != BoundaryKind::inflow) continue;
    q.add("U", "mean inflow velocity", dim::velocity, mean_inflow_speed(b));
    q.add("L", "channel height across the inflow", dim::length,
          d.length(across_axis(side_axis(side))));
    return;
  }
}

void add_gerstner_scales(const Scene& s, const GerstnerState& w, QuantityList& q) {
  const double k = 2.0 * std::numbers::pi / w.wavelength;
  q.add("k", "wave number", dim::wavenumber, k);
  q.add("A", "wave amplitude", dim::length, w.steepness / k);
  if (const auto g = gravity_magnitude(s)) {
    q.add("omega", "angular frequency (deep water)", dim::frequency, std::sqrt(*g * k));
  }
  q.add("H", "water depth (domain height)", dim::length, s.domain.length(1));
}

// U is the steady centreline speed a H^2 / (8 nu) the start-up flow tends to.
void add_poiseuille_scales(const Scene& s, QuantityList& q) {
  const double h = s.domain.length(1);
  if (s.body_force && s.fluid.viscous()) {
    const double a = s.body_force->norm();
    q.add("U", "peak (centreline) velocity", dim::velocity, a * h * h / (8.0 * *s.fluid.viscosity));
  }
  q.add("L", "channel height", dim::length, h);
}

void add_initial_scales(const Scene& s, QuantityList& q) {
  if (const auto* tg = s.initial_as<TaylorGreenState>()) {
    q.add("U", "vortex velocity amplitude", dim::velocity, tg->velocity);
    q.add("L", "vortex wavelength", dim::length, tg->wavelength);
  } else if (const auto* b = s.initial_as<TaylorGreen3DState>()) {
    q.add("U", "vortex velocity amplitude", dim::velocity, b->velocity);
    q.add("L", "1 / k (the wavelength over 2 pi)", dim::length,
          b->wavelength / (2.0 * std::numbers::pi));
  } else if (const auto* t = s.initial_as<TurbulenceState>()) {
    q.add("U", "rms velocity sqrt(<|u|^2>)", dim::velocity, std::sqrt(2.0 * t->energy));
    q.add("L", "peak wavelength 2 pi / k0", dim::length,
          2.0 * std::numbers::pi / t->peak_wavenumber);
  } else if (const auto* l = s.initial_as<ShearLayerState>()) {
    q.add("U", "layer velocity", dim::velocity, l->velocity);
    q.add("L", "box side", dim::length, s.domain.length(0));
  } else if (const auto* w = s.initial_as<GerstnerState>()) {
    add_gerstner_scales(s, *w, q);
  } else if (s.initial_as<PoiseuilleState>()) {
    add_poiseuille_scales(s, q);
  } else if (const auto* h = s.initial_as<HydrostaticState>()) {
    q.add("H", "water depth", dim::length, h->depth);
  } else if (const auto* drop = s.initial_as<DropState>()) {
    q.add("R", "drop radius", dim::length, drop->radius);
  } else if (const auto* w = s.initial_as<StandingWaveState>()) {
    q.add("a", "initial amplitude", dim::length, w->amplitude);
    q.add("lambda", "wavelength", dim::length, w->wavelength);
  } else if (const auto* c = s.initial_as<ColumnState>()) {
    q.add("W", "column width", dim::length, c->hi.x() - c->lo.x());
    q.add("H", "column height", dim::length, c->hi.y() - c->lo.y());
  } else if (s.initial_as<RestState>()) {
    add_boundary_scales(s, q);
  }
}

}  // namespace

std::vector<Quantity> scene_quantities(const Scene& scene) {
  QuantityList q;
  q.add("rho", "density", dim::density, scene.fluid.density);
  if (scene.fluid.viscous()) {
    q.add("nu", "kinematic viscosity", dim::kinematic_viscosity, *scene.fluid.viscosity);
  }
  if (scene.fluid.surface_tension) {
    q.add("sigma", "surface tension", dim::surface_tension, *scene.fluid.surface_tension);
  }
  if (scene.fluid.sound_speed) {
    q.add("c0", "speed of sound", dim::velocity, *scene.fluid.sound_speed);
  }
  if (const auto g = gravity_magnitude(scene)) {
    q.add("g", "gravitational acceleration", dim::acceleration, *g);
  }
  add_initial_scales(scene, q);
  if (!scene.bodies.empty()) {
    q.add("D", "body diameter", dim::length, 2.0 * scene.bodies.front().radius);
  }
  return q.take();
}

}  // namespace parallax
