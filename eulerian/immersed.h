#pragma once
// Fixed bodies (circles) on the MAC grid by a sharp immersed boundary: the no-slip condition is
// imposed where the body's boundary crosses the grid lines, not smeared over a kernel.
//
//   solid faces   a velocity point inside a body is not advanced: the predictor sets it to the
//                 body's velocity (zero) and the projection then moves it by dt G phi only, which
//                 is O(dt^2) with the incremental pressure and vanishes in a steady state;
//   cut links     a fluid velocity point P whose viscous-stencil neighbour N along axis a lies
//                 inside the body sees the wall instead, at the fraction theta of the way to N
//                 where the segment P N crosses the boundary:
//                   (u_N - u_P) / h   ->   (u_B - u_P) / (theta h),    u_B = 0,
//                 the symmetric Dirichlet discretisation of Gibou, Fedkiw, Cheng & Kang (2002,
//                 J. Comput. Phys. 176:205), second order in the solution; the Crank–Nicolson
//                 matrix stays symmetric positive definite, so CG still applies.
// The pressure Poisson problem is solved over the whole box as without a body (Fadlun, Verzicco,
// Orlandi & Mohd-Yusof 2000, J. Comput. Phys. 161:35); with zero velocity on the solid faces,
// D u = 0 makes the body impermeable. Convection reads the solid faces' (zero) velocities.
#include <string>
#include <vector>

#include "core/scene.h"
#include "eulerian/layout.h"
#include "eulerian/metrics.h"

namespace parallax::eulerian {

class ImmersedBoundary {
 public:
  ImmersedBoundary(const std::vector<Body>& bodies, const Layout& layout);

  // Owned flat entries (owned face index * dim + d) of the solid faces the momentum equation
  // would otherwise advance.
  const std::vector<long>& solid_entries() const { return solid_; }

  // out += scale * weight * (L_cut u - L u) at the fluid faces with cut links: the wall replaces
  // the solid neighbour (u_local ghosted; the wall value is zero for a body at rest).
  void correct_laplacian(const double* u_local, double scale, const double* weight,
                         double* out) const;
  // diag(-V L_cut) - diag(-V L) at every owned entry (added to the viscous diagonal), per unit nu.
  void add_stiffness_diagonal(double nu, double* diagonal) const;

  std::string describe() const;

 private:
  struct Link {
    long owned, self, neighbour;  // owned entry of P; ghosted entries of P and N
    double coefficient;           // 1 / (len h), the stencil weight of N in (L u)_P
    double theta;                 // P -> wall over P -> N
    double volume;                // V_P
  };
  std::vector<long> solid_;
  std::vector<Link> links_;
  std::size_t bodies_ = 0;
};

// Whether x lies inside the circle or sphere (strictly).
bool inside(const Vec& x, const Body& body);

// Where the segment from p (outside) to q (inside the circle or sphere) crosses its boundary, as
// a fraction of |q - p| in (0, 1].
double crossing_fraction(const Vec& p, const Vec& q, const Body& body);

}  // namespace parallax::eulerian
