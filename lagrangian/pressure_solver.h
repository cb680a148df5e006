#pragma once
// The linear solves with the pressure operator S = G W G^T of the label grid (constraint.h):
// symmetric positive definite (Taylor–Hood is inf-sup stable, so no spurious kernel; the one
// constant mode of a fully periodic grid is pinned). Two kinds:
//   direct: an LU factorisation (MUMPS, distributed), refreshed once per step and reused as the
//           simplified-Newton Jacobian of the next step's SHAKE iteration;
//   cg:     conjugate gradients with algebraic multigrid (PCGAMG), for grids too large to factor.
// PETSc options with the prefix `lagrangian_` override either (e.g. -lagrangian_pc_type).
#include <string>

#include "lagrangian/label_grid.h"

namespace parallax::lagrangian {

class PressureSolver {
 public:
  PressureSolver(const LabelGrid& grid, const std::string& kind, double rtol);
  Mat matrix() const { return s_; }
  // After the matrix has been assembled: factor it (direct) or rebuild the preconditioner (cg).
  void refresh();
  // x = S^-1 b with the last refreshed operator; SolverFailure when the solve diverges.
  void solve(::Vec b, ::Vec x);
  long solves() const { return solves_; }
  long iterations() const { return iterations_; }
  // The solve as configured (PETSc options included): "MUMPS LU", "CG + GAMG", ...
  std::string describe() const;

 private:
  MatHandle s_;
  KspHandle ksp_;
  long solves_ = 0, iterations_ = 0;
};

}  // namespace parallax::lagrangian
