#pragma once
// The convective term N(u) = div(u u) of the momentum equation on the staggered control volumes
// (each face's volume spans the halves of the two cells beside it), in the symmetry-preserving
// form of Verstappen & Veldman (2003, J. Comput. Phys. 187:343): the mass flux through each face
// of a control volume is the sum of the fluxes through the cell faces it is made of, and the
// transported velocity is the plain average of its two neighbours,
//   V_f N_d(f) = sum_a [F_a(f + e_a/2) (u_d(f) + u_d(f + e_a)) / 2
//                      - F_a(f - e_a/2) (u_d(f) + u_d(f - e_a)) / 2].
// With D u = 0 the discrete convection is then skew-symmetric: it conserves momentum and kinetic
// energy exactly (up to the time integration), on uniform and stretched grids alike.
// Time integration: second-order Adams–Bashforth with variable steps,
//   N* = (1 + r/2) N^n - (r/2) N^{n-1},  r = dt_n / dt_{n-1}  (Euler for the first step).
#include <string>
#include <vector>

#include "core/checkpoint.h"
#include "eulerian/layout.h"
#include "eulerian/metrics.h"

namespace parallax::eulerian {

class Advection {
 public:
  explicit Advection(const Layout& layout);
  // out += -dt N*, the Adams–Bashforth extrapolated convection, on the momentum faces; keeps N^n
  // for the next step.
  // `w_local`, when given, is the transporting velocity (mass fluxes / face areas; u itself when
  // null): the cut-cell fluxes of a scene with bodies (cut_flux.h).
  void add_explicit(const double* u_local, double dt, double* out, const double* w_local = nullptr);
  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);
  std::string describe() const;

 private:
  void evaluate(const double* u_local, const double* w_local, std::vector<double>& n) const;
  const Layout& layout_;
  StaggeredMetrics metrics_;
  std::vector<double> previous_, current_;  // N^{n-1}, N^n on the owned faces
  double previous_dt_ = 0.0;                // 0 before the first step
};

}  // namespace parallax::eulerian
