#pragma once
// The particles at t = 0, one recipe per initial state, on a lattice of spacing dx with the
// first row dx/2 from the box faces (so that wall dummies continue the lattice):
//   taylor_green: the whole periodic box, exact velocity and pressure;
//   rest, poiseuille: the whole box at rest (hydrostatic pressure under gravity);
//   hydrostatic: the tank filled to its depth, p = rho0 g (H - y);
//   column: the column, p = rho0 g (y_top - y);
//   gerstner: labels on a uniform grid in (a, b~), b~ = b - (kA^2/2)(e^{2kb} - 1) the equal-volume
//             relabelling (each particle then holds dx^2 exactly: the map (a, b~) -> X has unit
//             Jacobian), b found by Newton; particles at the exact positions X(a, b, 0) with the
//             exact velocities and pressures.
// Densities from the pressure by the equation of state, masses m = rho V with V = dx^d.
// The particle region (the cell grid's box) is the box with the wall layers, and half the box
// again beyond free-surface and open sides; leaving it loses a particle, except beyond an open
// side that gravity pulls back toward (a splash over the top of a tank comes down again).
#include <memory>

#include "core/scene.h"
#include "sph/system.h"

namespace parallax::sph {

// The box the cell grid covers: the domain, its wall layers, and half the box beyond an open
// side. `keep_lo`, `keep_hi` bound where a particle still counts (System::set_escape_bounds):
// the same box, except that beyond an open side gravity pulls back toward the fluid there is no
// bound.
struct ParticleRegion {
  Vec lo = Vec::Zero(), hi = Vec::Zero(), keep_lo = Vec::Zero(), keep_hi = Vec::Zero();
  Vec box_lo = Vec::Zero(), box_hi = Vec::Zero();  // the scene's box
  std::array<bool, 3> periodic{false, false, false};
};

ParticleRegion particle_region(const Scene& scene, const Settings& s);
// An empty system over the region, with its escape bounds.
std::unique_ptr<System> make_system(const Settings& s, const ParticleRegion& region);
// Fills s.fluid (and its per-particle labels for a wave), initial_count, hydrostatic_origin.
void place_fluid(const Scene& scene, System& s);
// Sets velocity, density and mass again from the initial state at the particles' current
// positions (after the arrangement was relaxed, sph/packing.h).
void reassign_fields(const Scene& scene, System& s);

}  // namespace parallax::sph
