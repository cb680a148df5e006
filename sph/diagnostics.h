#pragma once
// What the monitors and the end-of-run metrics read from the particles:
//   kinetic energy sum_a m_a |u_a|^2 / 2, max |u|, density error max |rho / rho0 - 1|;
//   front_position (dam break): the largest x of fluid particles within one kernel support of the
//     floor, plus dx/2 (a particle's extent; the column's face at t = 0 is then exact);
//   surface_elevation(x): where the fluid fraction C(x, y) = sum_b V_b W falls through 1/2 above
//     the free-surface particles within one support of x (a flat lattice surface lies dx/2 above
//     its top row, where C = 1/2);
//   pressure_profile_error (tank at rest): relative L2 difference between p and rho0 g (H - y)
//     over the particles more than one kernel support below the surface;
//   free-surface particles: div r below its threshold (sph/shifting.h).
#include <optional>

#include "core/scene.h"
#include "sph/interactions.h"
#include "sph/system.h"

namespace parallax::sph {

struct FluidSummary {
  double kinetic_energy = 0.0, max_velocity = 0.0, density_error = 0.0;
};

FluidSummary summarize(const System& s);
double front_position(const System& s, const Scene& scene);
std::optional<double> surface_elevation(const System& s, const Interactions& interactions,
                                        double x);
double pressure_profile_error(const System& s, const Scene& scene);
// Needs fluid.div_r from a concentration sweep.
long free_surface_particles(const System& s);
// Fluid particles beyond the scene's box along a non-periodic axis: a splash in flight above an
// open top (kept, System::set_escape_bounds).
long particles_outside_box(const System& s, const Scene& scene);

}  // namespace parallax::sph
