#pragma once
// The viscous term nu lap(u) (constant nu, div u = 0) per velocity component on its staggered
// control volume,
//   V_f (L u)_f = sum_a [A+ (u(f + e_a) - u(f)) / h+  -  A- (u(f) - u(f - e_a)) / h-],
// with A the control-volume faces and h the distances between the neighbouring velocities (wall
// ghosts mirrored, so a no-slip wall half a cell away enters as (u - U_wall) / (h / 2)).
// Time integration: Crank–Nicolson, the increment delta = u* - u^n solving
//   (V + a K) delta = V [rhs + a nu (L(u^n; bc^n) + L(u^n; bc^{n+1}))],  a = dt / 2,
// where K = -nu V L0 and L0 is L with homogeneous boundary values. V + a K is symmetric positive
// definite: CG
// with Jacobi (PETSc prefix viscous_), the increment extrapolated from the two previous ones as the
// initial guess (guess.h). Built only
// when the fluid is viscous.
#include <optional>
#include <string>
#include <vector>

#include "core/checkpoint.h"
#include "eulerian/boundary.h"
#include "eulerian/guess.h"
#include "eulerian/immersed.h"
#include "eulerian/layout.h"
#include "eulerian/metrics.h"

namespace parallax::eulerian {

class Viscous {
 public:
  // `immersed`, when the scene has bodies, replaces the solid neighbours by the wall and holds the
  // solid faces (the increment there is the right-hand side, unchanged).
  Viscous(const Layout& layout, const BoundaryConditions& bc, double nu, double rtol,
          const ImmersedBoundary* immersed = nullptr);
  double viscosity() const { return nu_; }
  // out += scale * L u on the momentum faces (u ghosted, its boundary values filled).
  void add_laplacian(const double* u_local, double scale, double* out) const;
  // Solves the Crank–Nicolson system for the increment: rhs (owned face array, momentum faces)
  // is replaced by delta. Returns the iterations; SolverFailure when CG does not converge.
  int solve(PetscVec rhs, double dt);
  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);
  std::string describe() const;

 private:
  void stiffness_diagonal();
  void assemble(double a);
  void apply_laplacian(const double* u, double scale, const double* weight, double* out,
                       bool assign) const;
  static PetscErrorCode multiply(Mat m, PetscVec x, PetscVec y);
  static PetscErrorCode diagonal(Mat m, PetscVec d);
  const Layout& layout_;
  const BoundaryConditions& bc_;
  const ImmersedBoundary* immersed_;
  StaggeredMetrics metrics_;
  double nu_, rtol_;
  double a_ = -1.0;   // dt / 2 of the current H
  MatHandle matrix_;  // H = V + a K, K = -nu V L0, matrix-free
  VecHandle stiffness_diagonal_, diagonal_, work_local_;
  std::vector<long> passive_;  // owned entries outside the momentum equation (boundary, ghosts)
  KspHandle ksp_;
  VecHandle rhs_, delta_, volume_;  // delta_: the last increment, the next initial guess
  std::optional<IncrementGuess> guess_;
};

}  // namespace parallax::eulerian
