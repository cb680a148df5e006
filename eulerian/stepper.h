#pragma once
// One time step of the incremental pressure-correction projection (Kim & Moin 1985; van Kan 1986;
// Brown, Cortez & Minion 2001, J. Comput. Phys. 168:464, "method II"), in five named stages:
//   explicit_tendency   r = dt [-N* - G p^{n-1/2} + f] + (nu dt / 2) [L(u^n; bc^n) + L(u^n;
//   bc^{n+1})] predict_velocity    u* = u^n + delta,  (I - (nu dt / 2) L0) delta = r,  u* =
//   u_b^{n+1} on the boundary solve_pressure      M phi = -V D u* / dt                     (D G phi
//   = D u* / dt) correct_velocity    u^{n+1} = u* - dt G phi                  (D u^{n+1} = 0 to the
//   solve's tolerance) update_pressure     p^{n+1/2} = p^{n-1/2} + phi - (nu / 2) D u* (rotational
//   form)
// N* is the Adams–Bashforth extrapolation of the convection (advection.h), the viscous term is
// Crank–Nicolson (viscous.h), p the kinematic pressure p / rho. Velocity is second order in dt;
// the rotational update keeps the pressure free of the O(dt) boundary layer of the standard one
// (Timmermans, Minev & van de Vosse 1996; Guermond, Minev & Shen 2006, CMAME 195:6011, §3.4).
#include <memory>
#include <optional>

#include "core/checkpoint.h"
#include "core/scene.h"
#include "core/solver.h"
#include "eulerian/advection.h"
#include "eulerian/boundary.h"
#include "eulerian/cut_flux.h"
#include "eulerian/guess.h"
#include "eulerian/immersed.h"
#include "eulerian/layout.h"
#include "eulerian/poisson.h"
#include "eulerian/settings.h"
#include "eulerian/viscous.h"

namespace parallax::eulerian {

struct StepStatistics {
  int poisson_iterations = 0;       // of the last step
  long poisson_iterations_sum = 0;  // over the steps taken (restarts included)
  int poisson_iterations_max = 0;
  long steps = 0;
  int viscous_iterations = 0;   // of the last step
  double divergence = 0.0;      // max h |D u| / U after the last projection
  double divergence_max = 0.0;  // over the run
};

// g + a: the one explicit body force of the momentum equation, with the scene's parts it sums.
struct UniformForce {
  Vec acceleration = Vec::Zero();
  std::vector<Term> parts;  // "gravity", "body force"
};

class Stepper {
 public:
  Stepper(const Scene& scene, const Layout& layout, const BoundaryConditions& bc,
          const Settings& settings);

  // The scene's initial velocity, projected so that D u = 0; p = 0.
  void initialise();
  void advance(double dt);

  double time() const { return t_; }
  PetscVec velocity_local() const { return u_local_; }  // ghosted, boundary values at time()
  PetscVec velocity() const { return u_; }
  PetscVec pressure() const { return p_; }  // kinematic, at time() - dt / 2
  const StepStatistics& statistics() const { return stats_; }
  // max over cells of sum_a |u_a| / w_a, the velocity scale standing in for a slower flow
  double advective_rate() const { return rate_; }
  const PoissonSolver& poisson() const { return *poisson_; }
  const Viscous* viscous() const { return viscous_ ? &*viscous_ : nullptr; }
  const ImmersedBoundary* immersed() const { return immersed_ ? &*immersed_ : nullptr; }
  PetscVec pressure_increment() const { return phi_; }
  double last_dt() const { return last_dt_; }
  double max_velocity() const { return u_max_; }
  // The terms of the momentum equation and the projection, each described by the component built
  // for it (`parallax info` and the run header print these).
  std::vector<Term> terms() const;

  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

 private:
  void explicit_tendency(double dt);
  void predict_velocity(double dt);
  int solve_pressure(double dt, double scale);
  void correct_velocity(double dt);
  void update_pressure();
  void refresh(double t);  // u_ -> u_local_ with the boundary values at t
  void measure();          // divergence, advective rate, velocity scale of the new state
  void divergence_of(const double* u_local, double* div) const;  // D u, cut fluxes included
  double max_speed(PetscVec u_local) const;
  double reference_speed(double speed) const;
  bool rotational() const { return viscous_ && settings_.rotational; }

  const Scene& scene_;
  const Layout& layout_;
  const BoundaryConditions& bc_;
  Settings settings_;
  Advection advection_;
  std::optional<CutFluxes> cut_;              // bodies with the option cut_cells
  std::optional<ImmersedBoundary> immersed_;  // when the scene has bodies
  std::optional<Viscous> viscous_;
  std::optional<UniformForce> force_;  // when the scene has gravity or a body force
  std::unique_ptr<PoissonSolver> poisson_;
  VecHandle u_, u_local_, work_local_, tendency_;        // faces
  VecHandle transport_, transport_local_;                // faces: cut_'s transporting velocity
  VecHandle p_, p_local_, phi_, phi_local_, rhs_, div_;  // cells
  std::optional<IncrementGuess> phi_guess_;
  double t_ = 0.0, last_dt_ = 0.0;
  double velocity_scale_ = 1.0;
  double u_max_ = 0.0, rate_ = 0.0, rate_floor_ = 0.0;  // u_max_: speed() of the state
  StepStatistics stats_;
};

}  // namespace parallax::eulerian
