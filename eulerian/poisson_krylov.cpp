// The pressure Poisson equation by PETSc: CG preconditioned by geometric multigrid on the DMDA
// hierarchy (multigrid.h) or by hypre's BoomerAMG, set up once and reused every step, with the
// previous increment as the initial guess. Options: prefix pressure_ (-pressure_ksp_monitor, ...).
// Convergence is tested on the true residual in the maximum norm (the divergence bound of
// poisson.h), computed only once the 2-norm CG monitors anyway allows it.
#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "core/errors.h"
#include "core/parallel.h"
#include "eulerian/multigrid.h"
#include "eulerian/poisson.h"
#include "eulerian/vcycle.h"

namespace parallax::eulerian {

namespace {

class KrylovPoisson : public PoissonSolver {
 public:
  KrylovPoisson(const Layout& layout, const BoundaryConditions& bc, PoissonMethod method,
                MatHandle matrix)
      : matrix_(std::move(matrix)),
        singular_(!bc.any_outflow()),
        cells_(static_cast<double>(layout.cell_count())) {
    PX_PETSC(DMCreateGlobalVector(layout.cell_dm(), weights_.out()));
    work_t_ = duplicate(weights_);
    work_v_ = duplicate(weights_);
    double w_min = INFINITY;
    {
      WriteArray w(weights_);
      const Strides at(layout.owned_cells());
      for_each(layout.owned_cells(), [&](int i, int j, int k) {
        const int idx[3] = {i, j, k};
        double h = INFINITY;
        for (int a = 0; a < layout.dim(); ++a) h = std::min(h, layout.axis(a).width(idx[a]));
        w[at.at(i, j, k)] = h / layout.cell_volume(i, j, k);
        w_min = std::min(w_min, w[at.at(i, j, k)]);
      });
    }
    weight_min_ = min_all(w_min);
    PX_PETSC(MatSetOption(matrix_, MAT_SPD, PETSC_TRUE));
    if (singular_) {
      PX_PETSC(MatNullSpaceCreate(world(), PETSC_TRUE, 0, nullptr, null_space_.out()));
      PX_PETSC(MatSetNullSpace(matrix_, null_space_));
      PX_PETSC(MatSetTransposeNullSpace(matrix_, null_space_));
    }
    if (method == PoissonMethod::multigrid) {
      vcycle_ = std::make_unique<CellMultigrid>(layout, bc);
      shell_ = matrix_free(layout);
      if (singular_) PX_PETSC(MatSetNullSpace(shell_, null_space_));
    }
    // The assembled matrix stays the preconditioning matrix, for a PC chosen by PETSc options.
    Mat op = shell_ ? shell_.get() : matrix_.get();
    PX_PETSC(KSPCreate(world(), ksp_.out()));
    PX_PETSC(KSPSetOptionsPrefix(ksp_, "pressure_"));
    PX_PETSC(KSPSetOperators(ksp_, op, matrix_));
    PX_PETSC(KSPSetType(ksp_, KSPCG));
    PX_PETSC(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
    PX_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
    PX_PETSC(KSPSetTolerances(ksp_, 0.0, 0.0, PETSC_DEFAULT, 500));
    PC pc;
    PX_PETSC(KSPGetPC(ksp_, &pc));
    if (method == PoissonMethod::boomeramg) {
      PX_PETSC(PCSetType(pc, PCHYPRE));
      PX_PETSC(PCHYPRESetType(pc, "boomeramg"));
      what_ = "CG + hypre BoomerAMG";
    } else if (method == PoissonMethod::pcmg) {
      configure_multigrid(layout, bc, pc);
    } else {
      PX_PETSC(PCSetType(pc, PCSHELL));
      PX_PETSC(PCShellSetContext(pc, vcycle_.get()));
      PX_PETSC(PCShellSetApply(pc, &KrylovPoisson::apply_vcycle));
      PX_PETSC(PCShellSetName(pc, "eulerian red-black multigrid V-cycle"));
      what_ = fmt::format(
          "CG + matrix-free multigrid V(1,1) ({} levels, red-black Gauss–Seidel, "
          "coarse grid of {} cells)",
          vcycle_->levels(), vcycle_->coarse_cells());
    }
    PX_PETSC(KSPSetFromOptions(ksp_));
    PX_PETSC(KSPSetConvergenceTest(ksp_, &KrylovPoisson::converged, this, nullptr));
    PX_PETSC(KSPSetUp(ksp_));
    KSPType type;
    PCType pc_type;
    PX_PETSC(KSPGetType(ksp_, &type));
    PX_PETSC(PCGetType(pc, &pc_type));
    const char* expected = method == PoissonMethod::boomeramg ? PCHYPRE
                           : method == PoissonMethod::pcmg    ? PCMG
                                                              : PCSHELL;
    if (std::string(type) != KSPCG || std::string(pc_type) != expected) {
      what_ = fmt::format("{} + {} (from PETSc options)", type, pc_type);
    }
  }

  int solve(PetscVec b, PetscVec phi, double tolerance) override {
    if (singular_) PX_PETSC(MatNullSpaceRemove(null_space_, b));
    tolerance_ = tolerance;
    PX_PETSC(KSPSolve(ksp_, b, phi));
    KSPConvergedReason reason;
    PX_PETSC(KSPGetConvergedReason(ksp_, &reason));
    PetscInt its = 0;
    PX_PETSC(KSPGetIterationNumber(ksp_, &its));
    if (reason < 0) {
      PetscReal residual = 0.0;
      PX_PETSC(KSPGetResidualNorm(ksp_, &residual));
      throw SolverFailure(
          fmt::format("the pressure Poisson solve ({}) did not converge: {} after "
                      "{} iterations (residual 2-norm {:.3g}, bound {:.3g})",
                      what_, reason_name(reason), its, residual, tolerance));
    }
    if (singular_) PX_PETSC(MatNullSpaceRemove(null_space_, phi));
    return static_cast<int>(its);
  }

  std::string describe() const override { return what_; }
  Mat matrix() const { return matrix_; }

 private:
  // M as a shell whose product is the V-cycle's stencil loop (no matrix traffic).
  MatHandle matrix_free(const Layout& layout) {
    MatHandle m;
    PetscInt n = 0;
    PX_PETSC(MatGetLocalSize(matrix_, &n, nullptr));
    PX_PETSC(
        MatCreateShell(world(), n, n, PETSC_DETERMINE, PETSC_DETERMINE, vcycle_.get(), m.out()));
    PX_PETSC(MatShellSetOperation(m, MATOP_MULT,
                                  reinterpret_cast<void (*)(void)>(&KrylovPoisson::multiply)));
    PX_PETSC(MatSetOption(m, MAT_SPD, PETSC_TRUE));
    return m;
  }

  static PetscErrorCode multiply(Mat m, PetscVec x, PetscVec y) {
    void* context = nullptr;
    PetscCall(MatShellGetContext(m, &context));
    try {
      static_cast<CellMultigrid*>(context)->multiply(x, y);
    } catch (const std::exception&) {
      return PETSC_ERR_LIB;
    }
    return 0;
  }

  static PetscErrorCode apply_vcycle(PC pc, PetscVec r, PetscVec z) {
    void* context = nullptr;
    PetscCall(PCShellGetContext(pc, &context));
    try {
      static_cast<CellMultigrid*>(context)->apply(r, z);
    } catch (const std::exception&) {
      return PETSC_ERR_LIB;
    }
    return 0;
  }

  // Converged when max_c |r_c| h_c / V_c <= tolerance; the true residual is formed only when
  // the 2-norm, at most sqrt(N) tolerance / min(h / V) then, allows it.
  static PetscErrorCode converged(KSP ksp, PetscInt, PetscReal rnorm, KSPConvergedReason* reason,
                                  void* context) {
    auto* self = static_cast<KrylovPoisson*>(context);
    *reason = KSP_CONVERGED_ITERATING;
    if (std::isnan(rnorm) || std::isinf(rnorm)) {
      *reason = KSP_DIVERGED_NANORINF;
      return 0;
    }
    if (rnorm * self->weight_min_ > self->tolerance_ * std::sqrt(self->cells_)) return 0;
    PetscVec r = nullptr;
    PetscCall(KSPBuildResidual(ksp, self->work_t_, self->work_v_, &r));
    PetscCall(VecPointwiseMult(self->work_t_, r, self->weights_));
    PetscReal worst = 0.0;
    PetscCall(VecNorm(self->work_t_, NORM_INFINITY, &worst));
    if (worst <= self->tolerance_) *reason = KSP_CONVERGED_ATOL;
    return 0;
  }

  void configure_multigrid(const Layout& layout, const BoundaryConditions& bc, PC pc) {
    grids_ = coarse_grids(layout);
    const int levels = static_cast<int>(grids_.size()) + 1;
    // PCMG's level l: 0 the coarsest, levels - 1 the cells.
    auto dm = [&](int l) {
      return l == levels - 1 ? layout.cell_dm() : grids_[levels - 2 - l].dm.get();
    };
    for (int l = 0; l + 1 < levels; ++l) {
      const CoarseGrid& g = grids_[levels - 2 - l];
      operators_.push_back(assemble_poisson(g.dm, g.axes, layout.dim(), bc));
    }
    PX_PETSC(PCSetType(pc, PCMG));
    PX_PETSC(PCMGSetLevels(pc, levels, nullptr));
    PX_PETSC(PCMGSetGalerkin(pc, PC_MG_GALERKIN_NONE));
    for (int l = 0; l < levels; ++l) {
      KSP smoother;
      PX_PETSC(PCMGGetSmoother(pc, l, &smoother));
      Mat a = l + 1 < levels ? operators_[l].get() : matrix_.get();
      PX_PETSC(KSPSetOperators(smoother, a, a));
      if (l == 0) continue;
      prolongations_.push_back(prolongation(dm(l - 1), dm(l), layout, bc));
      PX_PETSC(PCMGSetInterpolation(pc, l, prolongations_.back()));
      PX_PETSC(KSPSetType(smoother, KSPCHEBYSHEV));
      PC smoother_pc;
      PX_PETSC(KSPGetPC(smoother, &smoother_pc));
      PX_PETSC(PCSetType(smoother_pc, PCJACOBI));
    }
    const long coarse_cells = grids_.empty() ? layout.cell_count() : grids_.back().cells;
    KSP coarse;
    PX_PETSC(PCMGGetCoarseSolve(pc, &coarse));
    configure_coarse_solve(coarse, coarse_cells, singular_);
    what_ = fmt::format(
        "CG + PETSc PCMG ({} levels, Chebyshev/Jacobi smoothing, coarse grid of {} "
        "cells)",
        levels, coarse_cells);
  }

  MatHandle matrix_, shell_;
  NullSpaceHandle null_space_;
  KspHandle ksp_;
  std::unique_ptr<CellMultigrid> vcycle_;
  std::vector<CoarseGrid> grids_;
  std::vector<MatHandle> operators_, prolongations_;
  bool singular_ = true;
  double cells_ = 1.0, weight_min_ = 1.0, tolerance_ = 0.0;
  VecHandle weights_, work_t_, work_v_;  // h_c / V_c, and work space of the residual
  std::string what_;
};

class VariableKrylov : public VariablePoisson {
 public:
  VariableKrylov(const Layout& layout, const BoundaryConditions& bc)
      : layout_(layout),
        bc_(bc),
        solver_(layout, bc, PoissonMethod::boomeramg, assemble_poisson(layout, bc)) {}
  void set_coefficient(const double* beta) override {
    reassemble_poisson(solver_.matrix(), layout_, bc_, beta);
  }
  int solve(PetscVec b, PetscVec phi, double tolerance) override {
    return solver_.solve(b, phi, tolerance);
  }
  std::string describe() const override {
    return solver_.describe() + " on the variable-coefficient operator";
  }

 private:
  const Layout& layout_;
  const BoundaryConditions& bc_;
  KrylovPoisson solver_;
};

}  // namespace

std::unique_ptr<VariablePoisson> make_variable_poisson(const Layout& layout,
                                                       const BoundaryConditions& bc) {
  return std::make_unique<VariableKrylov>(layout, bc);
}

std::unique_ptr<PoissonSolver> make_krylov_poisson(const Layout& layout,
                                                   const BoundaryConditions& bc,
                                                   PoissonMethod method) {
  return std::make_unique<KrylovPoisson>(layout, bc, method, assemble_poisson(layout, bc));
}

std::unique_ptr<PoissonSolver> make_krylov_poisson(const Layout& layout,
                                                   const BoundaryConditions& bc, MatHandle matrix) {
  return std::make_unique<KrylovPoisson>(layout, bc, PoissonMethod::boomeramg, std::move(matrix));
}

}  // namespace parallax::eulerian
