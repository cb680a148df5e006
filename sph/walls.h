#pragma once
// Wall dummy particles (Adami, Hu & Adams 2012): layers of particles on the fluid's lattice
// continued outside the box on every `wall` and `exact` side, as many layers as the kernel
// support spans (ceil(2h / dx)), corners included, so that a fluid particle near a wall sees a
// full kernel. Masses rho0 dx^d. A moving wall (a lid) gives its dummies that wall velocity; a
// free-slip wall gives them viscous weight 0. Dummies of an `exact` side carry the scene's exact
// solution instead of an extrapolated state: velocity and pressure of the flow at their position
// (Gerstner's wave below its bottom label line, a Poiseuille channel's walls, ...).
#include <memory>

#include "core/analytic/exact_flow.h"
#include "core/scene.h"
#include "sph/eos.h"
#include "sph/particles.h"
#include "sph/settings.h"

namespace parallax::sph {

int wall_layers(const Settings& s);
// Layers of particles in an inflow or outflow buffer: one more than the walls', so that a
// particle placed at its back is beyond the support of every fluid particle.
int buffer_layers(const Settings& s);
// Lattice cells along an axis of the box (the box length over dx, rounded).
int lattice_cells(const Scene& scene, const Settings& s, int axis);
void build_walls(const Scene& scene, const Settings& s, WallParticles& walls);
// Appends the boundary particles of the scene's bodies (2D circles): rings at R - (k + 1/2) dx,
// k < wall_layers, each particle holding its share of its ring's annulus (volume 2 pi r dx / n),
// at rest, no-slip; those of the first body in monitor.forces carry on_body = 1.
void build_bodies(const Scene& scene, const Settings& s, WallParticles& walls);

// Sets the state of the dummies of `exact` sides from the exact flow at time t.
class ExactWalls {
 public:
  explicit ExactWalls(const Scene& scene);
  bool empty() const { return !flow_; }
  void update(WallParticles& walls, const Tait& eos, int dim, double t) const;

 private:
  std::unique_ptr<ExactFlow> flow_;
};

}  // namespace parallax::sph
