#pragma once
// The constrained symplectic step: RATTLE (Andersen 1983; Leimkuhler & Skeel 1994; Hairer, Lubich &
// Wanner, Geometric Numerical Integration, 2006, §VII.1.4) for the discrete Lagrangian
//   L = sum_n m_n |X_n'|^2 / 2 - V(X) + sum_v p_v C_v(X)        (constraint.h, terms.h)
// with the lumped (Gauss–Lobatto) mass M and W = M^-1 (zero on prescribed nodes):
//   v+      = v_n + (h/2) a(X_n) + W G(X_n)^T L / h                  kick
//   X_{n+1} = X_n + h v+,  C(X_{n+1}) = 0                             drift + SHAKE (Newton for L)
//   v_{n+1} = v+ + (h/2) a(X_{n+1}) + W G(X_{n+1})^T m,  G(X_{n+1}) v_{n+1} = 0   kick + projection
// Second order, symplectic, time-reversible. SHAKE is a simplified Newton iteration whose Jacobian
// G(X_k) W G(X_n)^T is replaced by S_n = G(X_n) W G(X_n)^T, factored once per step for the velocity
// projection of the step before. The pressure at t_{n+1} is p = 2 m / h (the first guess of the
// next SHAKE, L = h^2 p / 2). Split terms (viscosity) wrap the step by Strang splitting; a
// prescribed bottom line follows its exact motion.
#include <memory>
#include <vector>

#include "lagrangian/constraint.h"
#include "lagrangian/label_state.h"
#include "lagrangian/prescribed_line.h"
#include "lagrangian/pressure_solver.h"
#include "lagrangian/terms.h"

namespace parallax::lagrangian {

struct RattleOptions {
  double tolerance = 1e-12;  // on the constraint violation (weighted mean of J - J0, J units)
  int max_iterations = 50;
};

class Rattle {
 public:
  Rattle(const LabelGrid& grid, std::unique_ptr<Constraint> constraint,
         std::unique_ptr<PressureSolver> solver, ::Vec inverse_mass,
         std::vector<std::unique_ptr<KickTerm>> kicks,
         std::vector<std::unique_ptr<SplitTerm>> splits, std::unique_ptr<PrescribedLine> line,
         RattleOptions options);

  // From d, v holding the sampled initial state: positions onto C = 0, velocities onto G v = 0, and
  // the pressure from the second time derivative of the constraint.
  void start(LabelState& s);
  void step(LabelState& s, double h);
  // Rebuilds G and S at the state's positions (after a checkpoint is read).
  void restart(const LabelState& s) { linearise(s.d); }
  double potential_energy(const LabelState& s) const;
  int last_iterations() const { return iterations_; }
  double last_violation() const { return violation_; }
  long total_iterations() const { return total_iterations_; }
  // The dynamics, the constraint with its solver and the terms built, each described by itself.
  std::vector<Term> terms() const;
  void restore_counters(int last, double violation, long total) {
    iterations_ = last, violation_ = violation, total_iterations_ = total;
  }

 private:
  void kick(LabelState& s, double dt);
  // d += W G^T L with C(a + d) = 0, L starting from lambda_; W G^T L is left in corr_.
  void shake(LabelState& s);
  void linearise(::Vec d);
  // v += W G^T m with G v = 0; m left in multiplier_.
  void project(::Vec v);

  const LabelGrid& grid_;
  std::unique_ptr<Constraint> constraint_;
  std::unique_ptr<PressureSolver> solver_;
  ::Vec w_;
  std::vector<std::unique_ptr<KickTerm>> kicks_;
  std::vector<std::unique_ptr<SplitTerm>> splits_;
  std::unique_ptr<PrescribedLine> line_;
  RattleOptions options_;
  VecHandle d_local_, v_local_, force_, corr_, lambda_, residual_, delta_, multiplier_;
  int iterations_ = 0;
  long total_iterations_ = 0;
  double violation_ = 0.0;
};

}  // namespace parallax::lagrangian
