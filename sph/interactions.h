#pragma once
// The sweeps of one run, assembled once for its kernel, dimension and terms: the momentum sweep
// with the viscosity the scene needs (none, Monaghan or Morris), the continuity sweep with or
// without delta-SPH, Adami's wall extrapolation, the concentration sums of shifting, and kernel
// interpolation at points. The choice is made here, at start; each sweep is then one call with
// no test of a setting inside its pair loop (sph/sweep.h).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/vec.h"
#include "sph/system.h"

namespace parallax::sph {

// A Shepard estimate at a point: the weight sum_b V_b W, and the normalised p and u.
struct PointState {
  double weight = 0.0, p = 0.0;
  Vec u = Vec::Zero();
};

class Interactions {
 public:
  virtual ~Interactions() = default;
  // Adami et al. 2012: p_w, rho_w, u_viscous of every wall dummy from the fluid's p, rho, u_sweep.
  virtual void wall_pressure(System& s) const = 0;
  // F = du/dt into fluid.force (body forces included); returns the neighbour pairs inside the
  // support.
  virtual double momentum(System& s) const = 0;
  // D = drho/dt into fluid.drho; with `concentration` also grad C and div r (the same pass).
  virtual void continuity(System& s, bool concentration = false) const = 0;
  // grad C and div r into fluid.grad_c, fluid.div_r.
  virtual void concentration(System& s) const = 0;
  // Shepard-normalised velocity at points (NaN where no fluid particle is within the support).
  virtual void velocity_at(const System& s, std::span<const Vec> points,
                           std::span<Vec> out) const = 0;
  // The fluid's pressure and velocity at points, Shepard-normalised over fluid particles only
  // (sph/interpolation.h FluidState; weight 0 and NaN where none is within the support). Needs
  // the equation of state's p and V of the current densities.
  virtual void fluid_state_at(const System& s, std::span<const Vec> points,
                              std::span<PointState> out) const = 0;
  // The enstrophy <|w|^2> / 2 over the fluid (volume-weighted), w the kernel curl of the velocity
  // (sph/vorticity.h); the fluid's neighbours only (periodic boxes). Needs V of the current
  // densities.
  virtual double enstrophy(System& s) const = 0;
  // The fluid fraction C(x) = sum_b V_b W(x - x_b).
  virtual double fluid_fraction(const System& s, const Vec& point) const = 0;
};

std::unique_ptr<Interactions> make_interactions(const Settings& settings);

}  // namespace parallax::sph
