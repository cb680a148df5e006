#pragma once
// Particle shifting (Lind, Xu, Stansby & Rogers 2012, "Incompressible SPH for free surface
// flows: a generalised diffusion-based algorithm for stability and validations for impulsive
// flows and propagating waves", J. Comput. Phys. 231:1499; the form of Skillen et al. 2013 used
// by DualSPHysics): after each step every particle moves by
//   dr_a = -A h |u_a| dt grad C_a,   grad C_a = sum_b V_b grad_a W_ab,
// down the gradient of particle concentration, which keeps the distribution regular against the
// tensile instability and clumping (seed notes §11.4). On the free surface (div r_a below 1.5 in
// 2D, 2.75 in 3D) only the tangential part is kept, dr -= (dr . n) n with n = -grad C / |grad C|,
// so that the surface does not diffuse outward. Velocity and density ride along unchanged
// (the O(dr) correction is left out).
#include "sph/interactions.h"
#include "sph/system.h"

namespace parallax::sph {

double free_surface_threshold(int dim);

class Shifting {
 public:
  explicit Shifting(double coefficient) : coefficient_(coefficient) {}
  // `sums_ready`: grad C and div r are those of the current positions already (summed with the
  // step's last continuity sweep); otherwise they are summed here.
  void apply(System& s, const Interactions& interactions, double dt, bool sums_ready) const;

 private:
  double coefficient_;
};

}  // namespace parallax::sph
