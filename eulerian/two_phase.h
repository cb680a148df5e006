#pragma once
// Two immiscible fluids on the MAC grid, the liquid's volume fraction c carried by geometric VOF
// (vof.h): a free surface with the lighter fluid above it (fluid.above, air by default). One step
// from t^n (an incremental projection with a variable density; the pressure in Pa):
//   c^{n+1}          VOF advection by u^n (conservative, bounded for sum |u| dt / w <= 1/2)
//   u* = u^n + dt [-N* + V* + g - beta G p^n]   N* the Adams–Bashforth 2 convection
//                    (advection.h), V* the Adams–Bashforth 2 of the viscous stress,
//                    (1 / rho_f) div(2 mu D(u^n)) from c^n, beta = 1 / rho_f at
//                    c^{n+1/2} = (c^n + c^{n+1}) / 2
//   M_beta dp = -V D u* / dt (poisson.h), u^{n+1} = u* - dt beta G dp, p^{n+1} = p^n + dp
// The increment form solves for the small change of the pressure each step; the hydrostatic
// part, 1e4 Pa under a metre of water, is solved once at the start (a full-pressure solve would
// ask the residual for round-off relative to it).
// rho_f = rho_g + (rho_l - rho_g) c_f with c_f the mean of the face's two cells (so beta is the
// harmonic mean of 1 / rho, second order across a layered interface); in the cells, for the
// normal stress, mu = mu_g + (mu_l - mu_g) c; on the edges, for the shear stress, the harmonic
// mixture 1 / mu = c_e / mu_l + (1 - c_e) / mu_g at the mean c_e of the edge's cells, the
// effective viscosity of layers sheared along their interface. It also keeps mu_e / rho_f of the
// order of the fluids' kinematic viscosities where an edge touches the liquid and the face only
// the gas (an arithmetic mean there gives rho_l / (2 rho_g) times more, and the explicit step that
// much smaller). On the viscous standing wave the arithmetic mixture in the cells with the
// harmonic mean over an edge's cells converged at order 1.86 (errors 0.067, 0.0175, 0.0051 of a0
// at 32, 64, 128 cells per wavelength), the harmonic mixture at 2.38 (0.075, 0.0167, 0.0028).
// The convection is the non-conservative u . grad u, which a small-amplitude wave holds; a dam
// break at density ratio 833 runs at L/20 (front 17 % ahead of the experiments, like SPH's and
// interFoam's) but blows up at L/50 when the surge meets the far wall, and Gerstner's wave under
// air within two periods: those need momentum carried with the VOF's mass fluxes (Rudman 1998),
// not built yet.
// Surface tension, built only when the scene gives fluid.surface_tension (2D): the balanced-force
// continuum surface force (Brackbill, Kothe & Zemach 1992; Francois et al. 2006, J. Comput. Phys.
// 213:141) sigma kappa_f (c_R - c_L) / delta on each face, beta-weighted and differenced as the
// pressure gradient is, so that a pressure jump sigma kappa balances it exactly; the curvature by
// height functions (Cummins, Francois & Kothe 2005; Popinet 2009): in each cut cell the column
// sums of c over 7 cells along the normal's larger component, in the cell's column and its two
// neighbours, kappa = -H'' / (1 + H'^2)^(3/2) by central differences, where the columns' ends are
// full and empty; elsewhere the face takes the curvature of its cut neighbours.
// Stable steps: the VOF's and the advective CFL, the explicit AB2 diffusion 1 / (4 nu_eff
// sum 1/h^2), the explicit coupling of the surface and gravity, omega_max dt <= 1 with
// omega_max = sqrt(g pi / h) the shortest gravity wave the grid holds, and with surface tension
// the capillary wave's, dt <= sqrt((rho_l + rho_g) h^3 / (4 pi sigma)) (Brackbill et al. 1992).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/checkpoint.h"
#include "core/scene.h"
#include "core/solver.h"
#include "eulerian/advection.h"
#include "eulerian/boundary.h"
#include "eulerian/layout.h"
#include "eulerian/poisson.h"
#include "eulerian/settings.h"
#include "eulerian/vof.h"

namespace parallax::eulerian {

// The two fluids' properties: densities and dynamic viscosities (mu = rho nu).
struct TwoFluids {
  double rho_l = 1000.0, rho_g = 1.2, mu_l = 0.0, mu_g = 0.0;
  static TwoFluids from(const Scene& scene);
  bool viscous() const { return mu_l > 0.0 || mu_g > 0.0; }
  double density(double c) const { return rho_g + (rho_l - rho_g) * c; }
  double viscosity(double c) const { return mu_g + (mu_l - mu_g) * c; }
};

struct TwoPhaseStatistics {
  long steps = 0;
  int poisson_iterations = 0, poisson_iterations_max = 0;
  long poisson_iterations_sum = 0;
  double divergence = 0.0, divergence_max = 0.0;  // max h |D u| / U after the projection
};

class TwoPhaseStepper {
 public:
  TwoPhaseStepper(const Scene& scene, const Layout& layout, const BoundaryConditions& bc,
                  const Settings& settings);

  // c from the scene's initial state (standing_wave, column, hydrostatic), the fluids at rest.
  void initialise();
  void advance(double dt);
  // The smallest of the bounds above, for the state now; `cfl` scales the advective one.
  double stable_dt(double cfl) const;

  double time() const { return t_; }
  PetscVec velocity_local() const { return u_local_; }
  PetscVec pressure() const { return p_; }  // Pa
  const VolumeOfFluid& vof() const { return vof_; }
  const TwoFluids& fluids() const { return fluids_; }
  const TwoPhaseStatistics& statistics() const { return stats_; }
  double max_velocity() const;
  // sum over the faces of rho_f |u|^2 V_f / 2 (J, per unit depth in 2D)
  double kinetic_energy() const;
  // The cos(kx) mode of the surface's height, from c: (2 / (L_x L_z)) sum c cos(k x) V / sinc(k
  // dx / 2) (exact for a cell-averaged cosine on a uniform grid).
  double surface_mode(double wavelength) const;
  std::vector<Term> terms() const;
  // max over the faces of the largest mu acting on the face (cells, edges) over rho_f (m^2/s).
  double largest_viscous_diffusivity() const;

  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

 private:
  void refresh(double t);
  // out += dt [(1 + r/2) V^n - (r/2) V^{n-1}] on the momentum faces, V from c_old_local_.
  void add_viscous(double dt, double* out);
  void viscous_stress(const double* u, const double* c, std::vector<double>& out) const;
  // beta = 1 / rho_f on every face of the ghosted face array, from the mean of two fractions.
  void face_coefficient(const double* c_old, const double* c_new, double* beta) const;
  VecHandle local_cells(PetscVec p) const;  // p on the cell DMDA's ghosted array
  // The projection of u_local_ (u*, boundary values set): M_beta dp = -V D u* / dt into u_,
  // p_ += dp; returns the iterations.
  int project(double dt, double tolerance);
  void measure();  // the divergence of the state
  // The height-function curvature of the cut cells (NaN where the heights do not close) on the
  // VOF's ghosted box, from c now.
  void curvature();
  // out += dt beta sigma kappa_f (c_R - c_L) / delta on the momentum faces.
  void add_surface_tension(double dt, const double* beta, double* out);

  const Scene& scene_;
  const Layout& layout_;
  const BoundaryConditions& bc_;
  Settings settings_;
  TwoFluids fluids_;
  VolumeOfFluid vof_;
  Advection advection_;
  std::unique_ptr<VariablePoisson> poisson_;
  Vec gravity_ = Vec::Zero();
  VecHandle u_, u_local_, tendency_, beta_local_;
  VecHandle p_, dp_, rhs_, div_;
  VecHandle c_old_local_;          // c^n on the VOF's ghosted box
  std::optional<double> sigma_;    // surface tension (N/m), when the scene has it
  VecHandle kappa_, kappa_local_;  // curvature (1/m) on the VOF's cells
  std::vector<double> viscous_now_, viscous_before_;  // V^n, V^{n-1} on the owned faces
  double t_ = 0.0, previous_dt_ = 0.0, velocity_scale_ = 1.0;
  TwoPhaseStatistics stats_;
};

}  // namespace parallax::eulerian
