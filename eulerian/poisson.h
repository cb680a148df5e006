#pragma once
// The pressure Poisson equation of the projection, M phi = b with M = -V D G (projection.h): on
// each cell sum over its faces of A_f / delta_f (phi_c - phi_neighbour), no term across a face
// with given normal velocity (d phi / dn = 0), A_f / (w_c / 2) phi_c across an outflow face
// (phi = 0 there). Without an outflow M is singular with the constants as null space; b is then
// made consistent (mean removed) and phi is returned with zero mean.
#include <memory>
#include <string>

#include "eulerian/boundary.h"
#include "eulerian/layout.h"

namespace parallax::eulerian {

// M on the cell DMDA (the multigrid's coarse operators are Galerkin products of it).
MatHandle assemble_poisson(const Layout& layout, const BoundaryConditions& bc);
// M_beta = -V D beta G with a coefficient beta > 0 per face (1 / rho of a two-phase flow): the
// layout's ghosted face array (dof = dim), the face of a wall included. reassemble_poisson puts
// new values into the same nonzeros.
MatHandle assemble_poisson(const Layout& layout, const BoundaryConditions& bc, const double* beta);
void reassemble_poisson(Mat m, const Layout& layout, const BoundaryConditions& bc,
                        const double* beta);
// The same finite-volume operator on another grid of the box (a multigrid level).
MatHandle assemble_poisson(DM dm, const std::array<Axis, 3>& axes, int dim,
                           const BoundaryConditions& bc);

class PoissonSolver {
 public:
  virtual ~PoissonSolver() = default;
  // Solves M phi = b until the residual r = b - M phi satisfies max_c |r_c| h_c / V_c <= tolerance
  // (h_c the cell's smallest width): since r = V D u / dt after the projection, this bounds the
  // divergence by max h |D u| <= tolerance dt. phi holds the initial guess. Returns the iterations
  // (0 for a direct solve); SolverFailure with PETSc's reason when it does not converge.
  virtual int solve(PetscVec b, PetscVec phi, double tolerance) = 0;
  virtual std::string describe() const = 0;
};

// multigrid: CG + the matrix-free V-cycle (vcycle.h); pcmg: CG + PETSc's PCMG on the same
// hierarchy with Chebyshev/Jacobi smoothing; boomeramg: CG + hypre; fft: FFTW (periodic boxes).
enum class PoissonMethod { multigrid, pcmg, boomeramg, fft };

std::unique_ptr<PoissonSolver> make_krylov_poisson(const Layout& layout,
                                                   const BoundaryConditions& bc,
                                                   PoissonMethod method);
// CG + BoomerAMG on a matrix assembled elsewhere (the cut-cell operator of cut_flux.h).
std::unique_ptr<PoissonSolver> make_krylov_poisson(const Layout& layout,
                                                   const BoundaryConditions& bc, MatHandle matrix);
std::unique_ptr<PoissonSolver> make_fft_poisson(const Layout& layout);

// The variable-coefficient equation M_beta phi = b (a density that changes across an interface):
// CG + BoomerAMG on the assembled M_beta, whose preconditioner is set up again on the first solve
// after each set_coefficient (an algebraic hierarchy follows the coefficient's jumps, which a
// geometric one on the constant operator's levels would not).
class VariablePoisson : public PoissonSolver {
 public:
  virtual void set_coefficient(const double* beta_local) = 0;
};
// beta = 1 until the first set_coefficient.
std::unique_ptr<VariablePoisson> make_variable_poisson(const Layout& layout,
                                                       const BoundaryConditions& bc);
// The slab decomposition the FFT solver needs (cells per rank along the last axis).
std::vector<PetscInt> fft_slabs(const CartesianGrid& grid);

}  // namespace parallax::eulerian
