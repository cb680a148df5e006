#pragma once
// The vorticity scheme's time step (scheme `spectral` of the label solver). It solves the
// Lagrangian equations in the form of Buldakov's label model (notes: Buldakov 2013, 2014):
// continuity and the Cauchy invariant in the interior, momentum only along the free surface,
//   J = X_a Y_b - X_b Y_a = J0                          (seed notes 7.4-7.5)
//   u_a X_b - u_b X_a + v_a Y_b - v_b Y_a = J0 w0        (the 2D Cauchy invariant, curl of 7.8)
//   X_a X_tt + Y_a (Y_tt + g) = 0   on b = 0             (7.7 along the surface, p_a = 0 there)
//   Y = Y_exact on the bottom line b = -H_d.
// In time the invariant is taken at the midpoint, u = (X^{n+1} - X^n)/dt and X = (X^{n+1} + X^n)/2:
// that form is exactly linear in X^{n+1} (the quadratic terms of one component cancel), so each
// step conserves the discrete invariant of every cell to the Newton tolerance, whatever the
// resolution: the vortical modes that tangle a discretisation which only approximates it
// (README) have nothing to grow from. X_tt on the surface is the centred second difference
// (variable steps allowed), X_a at t^n: time-symmetric and second order. J at t^{n+1} is held to
// its discrete initial value. Newton with the LU of an earlier Jacobian (refactored when the
// iteration slows), to `tolerance` on each equation's residual.
#include <functional>
#include <string>

#include "lagrangian/spectral_grid.h"

namespace parallax {
class Checkpoint;
}

namespace parallax::lagrangian {

struct SpectralState {
  Field x, y;    // the displacements X - a and Y - b at the nodes at t
  Field vx, vy;  // (X(t) - X(t - dt_prev)) / dt_prev: the last step's mean velocity
  Field ax, ay;  // the acceleration at t - dt_prev (the last step's second difference)
  double t = 0.0, dt_prev = 0.0;
  // The nodal velocity at t (second order).
  Field velocity_x() const { return vx + 0.5 * dt_prev * ax; }
  Field velocity_y() const { return vy + 0.5 * dt_prev * ay; }
};

struct CauchyStepOptions {
  double tolerance = 1e-12;  // on the residuals, relative to their scales
  int max_iterations = 50;
};

class CauchyStep {
 public:
  // `bottom(t)` gives Y - b on the bottom row (1 x na) at t; `g` the gravity's magnitude (along
  // -y).
  CauchyStep(const SpectralGrid& grid, double g, std::function<Eigen::RowVectorXd(double)> bottom,
             CauchyStepOptions o);
  // Fixes the invariants (J and J w per cell) from the state at t = 0 (velocity in vx, vy).
  void start(const SpectralState& s);
  void step(SpectralState& s, double dt);

  // The discrete invariants and their current residuals.
  const Eigen::VectorXd& jacobian0() const { return j0_; }
  const Eigen::VectorXd& cauchy0() const { return omega0_; }
  // J per cell of the map with label gradient g (with the grid's products along a).
  Eigen::VectorXd jacobian(const SpectralGrid::Gradient& g) const;
  // J w per cell for the step from the map with gradient g0 at the mean velocity (u, v): the
  // midpoint value (the bilinear form is linear in the velocity).
  Eigen::VectorXd cauchy(const SpectralGrid::Gradient& g0, const Field& u, const Field& v) const;
  int last_iterations() const { return last_iterations_; }
  long total_iterations() const { return total_iterations_; }
  long factorizations() const { return factorizations_; }

  // The Newton iteration's own state: the Jacobian whose LU later steps reuse, the steps it was
  // made for and the counters. A restarted run that refactored instead would iterate differently
  // (its counters, and the iterates to the tolerance) from the uninterrupted run.
  void save(Checkpoint& c, const std::string& prefix) const;
  void load(const Checkpoint& c, const std::string& prefix);

 private:
  // The residual at (x1, y1); g0 is the gradient at the step's start, fixed over the step.
  Eigen::VectorXd residual(const SpectralState& s, const SpectralGrid::Gradient& g0,
                           const Field& x1, const Field& y1, double dt, double t1) const;
  // (X_a, Y_a) along the surface row at t.
  std::pair<Eigen::RowVectorXd, Eigen::RowVectorXd> surface_tangent(const SpectralState& s) const;
  void factor(const SpectralState& s, const SpectralGrid::Gradient& g0, const Field& x1,
              const Field& y1, double dt);

  const SpectralGrid& grid_;
  double g_;
  std::function<Eigen::RowVectorXd(double)> bottom_;
  CauchyStepOptions o_;
  Eigen::VectorXd j0_, omega0_;
  Eigen::MatrixXd jacobian_;  // the matrix lu_ factors (kept for checkpoints)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  bool factored_ = false;
  double factored_dt_ = 0, factored_dt_prev_ = 0;
  int last_iterations_ = 0;
  long total_iterations_ = 0, factorizations_ = 0;
  double omega_scale_ = 1.0;
};

}  // namespace parallax::lagrangian
