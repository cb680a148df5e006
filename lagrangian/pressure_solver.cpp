#include "lagrangian/pressure_solver.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/parallel.h"

namespace parallax::lagrangian {

PressureSolver::PressureSolver(const LabelGrid& grid, const std::string& kind, double rtol) {
  LAG_PETSC(DMCreateMatrix(grid.vertices(), s_.out()));
  LAG_PETSC(MatSetOption(s_, MAT_SYMMETRIC, PETSC_TRUE));
  LAG_PETSC(KSPCreate(world(), ksp_.out()));
  LAG_PETSC(KSPSetOptionsPrefix(ksp_, "lagrangian_"));
  PC pc = nullptr;
  LAG_PETSC(KSPGetPC(ksp_, &pc));
  if (kind == "direct") {
    LAG_PETSC(KSPSetType(ksp_, KSPPREONLY));
    LAG_PETSC(PCSetType(pc, PCLU));
    LAG_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  } else {
    LAG_PETSC(KSPSetType(ksp_, KSPCG));
    LAG_PETSC(PCSetType(pc, PCGAMG));
    LAG_PETSC(KSPSetTolerances(ksp_, rtol, 1e-300, PETSC_DEFAULT, 1000));
    LAG_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_FALSE));
  }
  LAG_PETSC(KSPSetFromOptions(ksp_));
}

void PressureSolver::refresh() {
  LAG_PETSC(KSPSetOperators(ksp_, s_, s_));
  LAG_PETSC(KSPSetUp(ksp_));
}

void PressureSolver::solve(::Vec b, ::Vec x) {
  LAG_PETSC(KSPSolve(ksp_, b, x));
  KSPConvergedReason reason;
  LAG_PETSC(KSPGetConvergedReason(ksp_, &reason));
  if (reason < 0) {
    throw SolverFailure(
        fmt::format("the label pressure solve did not converge: {}", KSPConvergedReasons[reason]));
  }
  PetscInt its = 0;
  LAG_PETSC(KSPGetIterationNumber(ksp_, &its));
  ++solves_;
  iterations_ += its;
}

std::string PressureSolver::describe() const {
  KSPType type = nullptr;
  PCType pc_type = nullptr;
  PC pc = nullptr;
  LAG_PETSC(KSPGetType(ksp_, &type));
  LAG_PETSC(KSPGetPC(ksp_, &pc));
  LAG_PETSC(PCGetType(pc, &pc_type));
  const std::string ksp(type), preconditioner(pc_type);
  if (ksp == KSPPREONLY && preconditioner == PCLU) {
    MatSolverType package = nullptr;
    LAG_PETSC(PCFactorGetMatSolverType(pc, &package));
    return fmt::format("{} LU", package ? package : "PETSc");
  }
  if (ksp == KSPCG && preconditioner == PCGAMG) return "CG + GAMG";
  return fmt::format("{} + {} (from PETSc options)", ksp, preconditioner);
}

}  // namespace parallax::lagrangian
