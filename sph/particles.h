#pragma once
// The particle sets, stored as structures of arrays (one std::vector per quantity and axis) so
// that the pair loops read neighbours contiguously once the sets are sorted by cell.
//   Fluid particles carry x, u, rho and m (state), and the rates of the last sweeps:
//   F = du/dt (momentum) and D = drho/dt (continuity), which the integrators reuse.
//   Wall particles are Adami et al. (2012) dummy particles: fixed positions, a prescribed wall
//   velocity u_w (continuity, no penetration), the velocity seen by viscous terms (2 u_w - u~ for
//   no-slip, weight 0 for free slip) and a pressure extrapolated from the fluid each stage (or
//   the exact one on an `exact` side).
#include <array>
#include <map>
#include <string>
#include <vector>

namespace parallax::sph {

using Column = std::vector<double>;
using Axes = std::array<Column, 3>;

struct FluidParticles {
  // State: permuted on every re-sort, saved in checkpoints.
  Axes x, u;
  Column rho, mass;
  Axes force;    // F = du/dt of the last momentum sweep (without body forces)
  Column drho;   // D = drho/dt of the last continuity sweep
  Column id;     // index at t = 0 (for output and per-particle diagnostics)
  Axes x_build;  // positions when the cell lists were last built
  Axes u_sweep;  // the velocity the momentum sweep sees (the stage's predictor)
  std::map<std::string, Column> extra;  // per-particle diagnostics (orbit extents, labels)

  // Work arrays, recomputed before each sweep.
  Column p, p_over_rho2, inv_rho, volume, rho_dynamic;
  Axes grad_c;   // shifting: grad C = sum V_b grad W_ab
  Column div_r;  // free-surface indicator div r = -sum V_b r_ab . grad W_ab
  // The part of F due to the measured body's boundary particles (sized only when a body's force
  // is measured, sph/body_forces.h).
  Axes body_force;
  bool measure_body = false;

  long size() const { return static_cast<long>(rho.size()); }
  void resize(long n);
  // Sizes the work arrays to the state's particle count.
  void resize_work();
  // The state columns with their names (permutation, removal, checkpoints).
  std::vector<std::pair<std::string, Column*>> state_columns();
  // Reorders the state: new[i] = old[order[i]].
  void permute(const std::vector<int>& order);
  // Drops the particles whose flag is set, keeping the order of the others.
  void remove(const std::vector<char>& drop);
};

struct WallParticles {
  Axes x;
  Axes u_wall;            // prescribed wall velocity (zero unless the wall moves)
  Axes u_viscous;         // velocity seen by viscous terms
  Axes accel;             // wall acceleration a_w (Adami's extrapolation)
  Column viscous_weight;  // 1 no-slip, 0 free slip
  Column on_body;         // 1 on the body whose force is measured, else 0
  Column p, rho, p_over_rho2, inv_rho, mass, volume;
  std::vector<int> exact;  // indices of dummies that carry the exact solution (`exact` sides)

  long size() const { return static_cast<long>(p.size()); }
  void resize(long n);
  void permute(const std::vector<int>& order);
};

}  // namespace parallax::sph
