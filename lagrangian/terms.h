#pragma once
// The terms a scene adds to the label dynamics, chosen once at start (no viscosity: no viscous
// term).
//   Kick terms: forces from a potential, integrated in the two half kicks of RATTLE. Gravity
//     (seed notes (7.7), g = grad G): V(X) = -rho int (g . X) J(X) da db, the potential energy of
//     the region the fluid occupies (gravity.cpp says why not the node sum). Hourglass control: V =
//     (kappa/2) int (J - J0)^2 da db on the modes the constraints do not see
//     (hourglass_control.cpp).
//   Split terms: integrated by Strang splitting, half a step before and after RATTLE, at fixed
//     positions and keeping G v = 0. Viscosity (seed notes §7.5, Gerber 1949): the Lagrangian
//     Laplacian nu J^-1 [X_j, X_k, J^-1 [X_j, X_k, X_i,t]] in its weak (Galerkin) form on the label
//     elements,
//       M dv/dt = -mu K(X) v,  K_ln = int_e (grad_xi N_l)^T adj(F) adj(F)^T / det(F) (grad_xi N_n)
//       dxi deta
//     with F = dX/dxi, integrated by Heun's method (second order) with a velocity projection per
//     stage.
#include <functional>
#include <memory>
#include <string>

#include "core/solver.h"
#include "core/vec.h"
#include "lagrangian/label_grid.h"
#include "lagrangian/label_state.h"

namespace parallax::lagrangian {

class KickTerm {
 public:
  virtual ~KickTerm() = default;
  // y += scale a(X) on the free nodes: a kick of the velocity (scale dt), or the acceleration
  // for the initial pressure (scale 1).
  virtual void add_acceleration(const LabelState& s, ::Vec y, double scale) const = 0;
  virtual double potential_energy(const LabelState& s) const = 0;
  virtual Term describe() const = 0;  // what `parallax info` lists
};

// Projects a velocity onto G v = 0 at the current positions (the integrator provides it).
using VelocityProjection = std::function<void(::Vec v)>;

class SplitTerm {
 public:
  virtual ~SplitTerm() = default;
  virtual void advance(LabelState& s, double dt, const VelocityProjection& project) = 0;
  // The largest stable dt of the split integration.
  virtual double stable_dt() const = 0;
  virtual Term describe() const = 0;
};

std::unique_ptr<KickTerm> make_gravity(const LabelGrid& grid, const Vec& g, double density,
                                       ::Vec inverse_mass);
std::unique_ptr<KickTerm> make_hourglass_control(const LabelGrid& grid, double kappa,
                                                 std::function<double(double)> j0,
                                                 ::Vec inverse_mass);
std::unique_ptr<SplitTerm> make_viscosity(const LabelGrid& grid, double density, double nu,
                                          ::Vec inverse_mass);

}  // namespace parallax::lagrangian
