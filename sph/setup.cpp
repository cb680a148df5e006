#include "sph/setup.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "core/analytic/gerstner.h"
#include "core/analytic/random_vortices.h"
#include "core/analytic/shear_layer.h"
#include "core/analytic/taylor_green.h"
#include "core/errors.h"
#include "sph/open_boundaries.h"
#include "sph/walls.h"

namespace parallax::sph {

namespace {

struct Seed {
  Vec x = Vec::Zero(), u = Vec::Zero();
  double p = 0.0;
  double label_a = 0.0, label_b = 0.0;
};

// Lattice points lo + (i + 1/2) dx of the box that lie in [rlo, rhi].
std::vector<Seed> lattice(const Scene& scene, const Settings& s, const Vec& rlo, const Vec& rhi) {
  const Domain& d = scene.domain;
  std::array<int, 3> n{1, 1, 1};
  for (int a = 0; a < s.dim; ++a) n[a] = lattice_cells(scene, s, a);
  const double tol = 1e-9 * s.dx;
  std::vector<Seed> out;
  std::array<int, 3> i{0, 0, 0};
  for (i[2] = 0; i[2] < n[2]; ++i[2]) {
    for (i[1] = 0; i[1] < n[1]; ++i[1]) {
      for (i[0] = 0; i[0] < n[0]; ++i[0]) {
        Seed seed;
        bool inside = true;
        for (int a = 0; a < s.dim; ++a) {
          seed.x[a] = d.lo[a] + (i[a] + 0.5) * s.dx;
          inside = inside && seed.x[a] >= rlo[a] - tol && seed.x[a] <= rhi[a] + tol;
        }
        if (inside) out.push_back(seed);
      }
    }
  }
  return out;
}

std::vector<Seed> gerstner_seeds(const Scene& scene, const Settings& s) {
  if (s.dim != 2) throw InputError(fmt::format("{}: the Gerstner wave is 2D", scene.file));
  const Gerstner wave = Gerstner::from_scene(scene);
  const Domain& d = scene.domain;
  const int na = lattice_cells(scene, s, 0);
  std::vector<Seed> out;
  for (int j = 0; - (j + 0.5) * s.dx > d.lo[1] - 1e-9 * s.dx; ++j) {
    const double b = wave.unrelabel(-(j + 0.5) * s.dx);
    for (int i = 0; i < na; ++i) {
      Seed seed;
      seed.label_a = d.lo[0] + (i + 0.5) * s.dx;
      seed.label_b = b;
      seed.x = wave.position(seed.label_a, b, 0.0);
      seed.x[0] = d.lo[0] + std::fmod(seed.x[0] - d.lo[0] + d.length(0), d.length(0));
      seed.u = wave.label_velocity(seed.label_a, b, 0.0);
      seed.p = wave.label_pressure(b);
      out.push_back(seed);
    }
  }
  return out;
}

// A channel's inflow continued through the box: the velocity of the first inflow side's profile
// at t = 0 at x (zero without an inflow side, or when the inflow starts from zero).
Vec inflow_start(const Scene& scene, const Vec& x) {
  const Domain& d = scene.domain;
  for (int side = 0; side < 2 * d.dim; ++side) {
    if (d.sides[side].kind != BoundaryKind::inflow) continue;
    const int axis = side / 2;
    Vec u = inflow_profile(scene, side, x, 0.0);
    const double speed = u[axis];
    // Around a body (2D circles): the potential flow past it in a stream of this local speed
    // (the doublet U R^2 / r^2), which an incompressible start reaches at t = 0+; the bare profile
    // would run into the body's front and away from its back, opening a void there.
    if (d.dim == 2) {
      for (const Body& body : scene.bodies) {
        const Vec r = x - body.center;
        const double r2 = r.squaredNorm(), a2 = body.radius * body.radius;
        if (r2 < a2) continue;
        const int t = 1 - axis;  // the transverse axis
        const double q = a2 / (r2 * r2);
        u[axis] -= speed * q * (r[axis] * r[axis] - r[t] * r[t]);
        u[t] -= speed * q * 2.0 * r[axis] * r[t];
      }
    }
    return u;
  }
  return Vec::Zero();
}

// The initial velocity and pressure at a seed's position.
void fields_at(const Scene& scene, const Settings& s, const RandomVortices* vortices, Seed& seed) {
  const Domain& d = scene.domain;
  const double rho0 = scene.fluid.density, g = scene.gravity ? scene.gravity->norm() : 0.0;
  seed.u = Vec::Zero();
  if (scene.initial_as<TaylorGreenState>()) {
    const TaylorGreen tg = TaylorGreen::from_scene(scene);
    seed.u = tg.velocity(seed.x, 0.0), seed.p = tg.pressure(seed.x, 0.0);
  } else if (const auto* tg3 = scene.initial_as<TaylorGreen3DState>()) {
    // Brachet's field with its incompressible pressure: no acoustic start-up transient.
    seed.u = taylor_green_3d_velocity(*tg3, d, seed.x);
    seed.p = taylor_green_3d_pressure(*tg3, d, rho0, seed.x);
  } else if (scene.initial_as<TurbulenceState>()) {
    // The incompressible field's velocity and pressure: no acoustic start-up transient.
    seed.u = vortices->velocity(seed.x), seed.p = vortices->pressure(seed.x);
  } else if (const auto* layer = scene.initial_as<ShearLayerState>()) {
    // At rest pressure: the sine's pressure is O(rho U^2 delta), a weak start-up wave.
    seed.u = shear_layer_velocity(*layer, d, seed.x), seed.p = 0.0;
  } else if (const auto* c = scene.initial_as<ColumnState>()) {
    seed.p = rho0 * g * (c->hi[1] - seed.x[1]);
  } else if (const auto* h = scene.initial_as<HydrostaticState>()) {
    seed.p = rho0 * g * (d.lo[1] + h->depth - seed.x[1]);
  } else {
    seed.p = rho0 * g * (d.hi[1] - seed.x[1]);
  }
  // Flow through open sides starts as an incompressible solver's does at t = 0+: the inflow's
  // flux through the whole channel at the outflow's reference pressure (from rest, the
  // impulsive inflow would send a pressure wave rho0 c0 U down the channel instead).
  if (d.has(BoundaryKind::inflow) || d.has(BoundaryKind::outflow)) {
    seed.u = inflow_start(scene, seed.x);
    seed.p += s.outflow_pressure;
  }
}

std::vector<Seed> seeds(const Scene& scene, const Settings& s) {
  const Domain& d = scene.domain;
  if (scene.initial_as<GerstnerState>()) return gerstner_seeds(scene, s);
  Vec lo = d.lo, hi = d.hi;
  if (const auto* c = scene.initial_as<ColumnState>()) lo = c->lo, hi = c->hi;
  if (const auto* h = scene.initial_as<HydrostaticState>()) hi[1] = d.lo[1] + h->depth;
  auto out = lattice(scene, s, lo, hi);
  // No fluid inside a body: its boundary particles fill it (sph/walls.h build_bodies).
  std::erase_if(out, [&](const Seed& seed) {
    for (const Body& b : scene.bodies) {
      if ((seed.x - b.center).norm() < b.radius) return true;
    }
    return false;
  });
  std::unique_ptr<RandomVortices> vortices;
  if (scene.initial_as<TurbulenceState>())
    vortices = std::make_unique<RandomVortices>(RandomVortices::from_scene(scene));
  for (auto& seed : out) fields_at(scene, s, vortices.get(), seed);
  return out;
}

// Density and mass from a seed's pressure: rho = rho(p), m = rho dx^d.
void set_particle(System& s, long i, const Seed& seed) {
  FluidParticles& f = s.fluid;
  for (int a = 0; a < 3; ++a) f.x[a][i] = seed.x[a], f.u[a][i] = seed.u[a];
  f.rho[i] = s.eos.density(seed.p);
  f.mass[i] = f.rho[i] * s.settings.volume();
}

}  // namespace

ParticleRegion particle_region(const Scene& scene, const Settings& s) {
  const Domain& d = scene.domain;
  ParticleRegion r{d.lo, d.hi, d.lo, d.hi, d.lo, d.hi, {false, false, false}};
  const double wall = (wall_layers(s) + 1) * s.dx;
  for (int a = 0; a < s.dim; ++a) {
    r.periodic[a] = d.periodic(a);
    if (r.periodic[a]) continue;
    for (int upper = 0; upper < 2; ++upper) {
      const Boundary& b = d.sides[2 * a + upper];
      const bool solid = b.kind == BoundaryKind::wall || b.kind == BoundaryKind::exact;
      // An open (inflow, outflow) side: its buffer and a spacing (sph/open_boundaries.h).
      const bool open = b.kind == BoundaryKind::inflow || b.kind == BoundaryKind::outflow;
      const double margin = solid ? wall : open ? (buffer_layers(s) + 1) * s.dx : 0.5 * d.length(a);
      // Gravity brings a particle beyond this open side back (outward normal against g).
      const bool returns = !solid && (upper ? s.acceleration[a] < 0.0 : s.acceleration[a] > 0.0);
      if (upper) {
        r.hi[a] += margin;
        r.keep_hi[a] = returns ? INFINITY : r.hi[a];
      } else {
        r.lo[a] -= margin;
        r.keep_lo[a] = returns ? -INFINITY : r.lo[a];
      }
    }
  }
  if (s.dim == 2) r.lo[2] = r.hi[2] = r.keep_lo[2] = r.keep_hi[2] = r.box_lo[2] = r.box_hi[2] = 0.0;
  return r;
}

std::unique_ptr<System> make_system(const Settings& s, const ParticleRegion& region) {
  auto system = std::make_unique<System>(s, region.lo, region.hi, region.periodic);
  system->set_escape_bounds(region.keep_lo, region.keep_hi, region.box_lo, region.box_hi);
  return system;
}

void place_fluid(const Scene& scene, System& s) {
  const Settings& set = s.settings;
  const std::vector<Seed> all = seeds(scene, set);
  if (all.empty()) {
    throw InputError(fmt::format("{}: no fluid particle at spacing {:g} m", scene.file, set.dx));
  }
  FluidParticles& f = s.fluid;
  const bool wave = scene.initial_as<GerstnerState>() != nullptr;
  if (wave) f.extra["label_a"], f.extra["label_b"];
  f.resize(static_cast<long>(all.size()));
  double top = -INFINITY;
  const Vec down = set.acceleration.norm() > 0 ? Vec(set.acceleration.normalized()) : Vec::Zero();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Seed& seed = all[i];
    set_particle(s, static_cast<long>(i), seed);
    f.id[i] = static_cast<double>(i);
    if (wave) f.extra["label_a"][i] = seed.label_a, f.extra["label_b"][i] = seed.label_b;
    if (-down.dot(seed.x) > top) top = -down.dot(seed.x), s.hydrostatic_origin = seed.x;
  }
  s.hydrostatic_origin -= 0.5 * set.dx * down;

  s.initial_count = f.size();
}

void reassign_fields(const Scene& scene, System& s) {
  FluidParticles& f = s.fluid;
  std::unique_ptr<RandomVortices> vortices;
  if (scene.initial_as<TurbulenceState>())
    vortices = std::make_unique<RandomVortices>(RandomVortices::from_scene(scene));
  for (long i = 0; i < f.size(); ++i) {
    Seed seed;
    seed.x = Vec(f.x[0][i], f.x[1][i], f.x[2][i]);
    fields_at(scene, s.settings, vortices.get(), seed);
    set_particle(s, i, seed);
  }
}

}  // namespace parallax::sph
