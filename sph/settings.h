#pragma once
// The numerical choices of one SPH run, resolved once from the scene, its level and its
// `solvers: sph:` options: kernel and smoothing length, speed of sound, which dissipative and
// regularising terms exist, the integrator. Every later object is built from this; nothing
// downstream re-reads the options.
//   h = (h/dx) dx (default 1.3; above 1.5 particles pair, seed §11.2.1);
//   c0 = fluid.sound_speed, or factor * max(U, sqrt(|g| H), sqrt(|f| L)) with the scene's velocity
//   scale U, fluid height H and body force f over the box length L (so |rho/rho0 - 1| ~
//   1/factor^2).
#include <string>
#include <vector>

#include "core/options.h"
#include "core/scene.h"
#include "sph/kernels.h"

namespace parallax::sph {

enum class IntegratorKind { verlet, symplectic };

struct Settings {
  int dim = 2;
  KernelKind kernel = KernelKind::wendland_c2;
  double dx = 0.0;  // particle spacing (m)
  double h_over_dx = 1.3;
  double h = 0.0;  // smoothing length (m)
  double rho0 = 1.0;
  double c0 = 0.0;     // speed of sound (m/s)
  double nu = 0.0;     // kinematic viscosity; 0: inviscid (artificial viscosity instead)
  double alpha = 0.0;  // Monaghan's artificial viscosity, inviscid fluids only; 0: none
  double delta = 0.0;  // delta-SPH density diffusion; 0: none
  bool hydrostatic_correction = false;  // Fourtakas et al. 2019, under gravity
  IntegratorKind integrator = IntegratorKind::verlet;
  bool shifting = false;  // Lind et al. 2012 particle shifting
  double shifting_coefficient = 2.0;
  bool relaxed_arrangement = false;  // perturbed and packed initial particles (sph/packing.h)
  double skin = 0.05;                // neighbour-cell margin, fraction of the kernel support
  double cfl = 0.5;                  // acoustic Courant number: dt <= cfl h / (c + |u|)
  Vec acceleration = Vec::Zero();    // gravity plus body force
  double outflow_pressure = 0.0;     // the outflow buffers' reference pressure (Pa)
  bool tensile_control = false;      // difference pressure form where p < 0 (sph/momentum.h)
  std::vector<std::string> warnings;

  double support() const { return 2.0 * h; }
  double volume() const;  // dx^dim
};

OptionSchema sph_option_schema();
// The scene's sph options, or the defaults when it has no `solvers: sph:` block.
Options sph_options(const Scene& scene);
// The particle spacing of a level: `spacing`, or the box length along x over cells[0].
double particle_spacing(const Scene& scene, const Resolution& level);
double speed_of_sound(const Scene& scene, const Options& options);
Settings resolve_settings(const Scene& scene, const Resolution& level);

}  // namespace parallax::sph
