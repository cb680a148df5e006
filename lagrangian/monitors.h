#pragma once
// What the label solver watches every step (monitor.csv columns and end-of-run metrics):
//   energy        E = sum m |v|^2 / 2 + V(X); drift max |E(t) - E(0)| / E_kin(0);
//   constraint    the SHAKE violation (projection of J - J0 on {1, xi, eta}) and max |J - J0| at
//   the
//                 Gauss points (a discretisation error: J is a polynomial of degree 3 per axis);
//   Cauchy        J w = J0 w0 (2D Cauchy invariant, seed notes §7.3.3 curl of (7.8)), J w = u_a .
//   X_b -
//                 u_b . X_a, against its exact value and its own initial value; Weber's integral
//                 u . X_{a_j} - w_j - phi_{a_j} against Gerstner's w and phi; the circulation of u
//                 along each label row, Kelvin's invariant (inviscid flows);
//   hourglass     the kinetic energy of the element-to-element sign alternation of the node
//                 velocities along each periodic label direction (u(node + 2) = -u(node): the
//                 Bloch wavenumber pi/h of the hourglass and checkerboard modes of Q1 pairings),
//                 over the kinetic energy. Translation by one element leaves the discrete
//                 equations unchanged, so in the linear limit a smooth wave's modes never reach
//                 it: it stays at round-off unless a grid mode there is unstable and grows;
//   node alternation  the same for the node-to-node alternation (-1)^i, which on Q2 also holds
//                 the vertex/mid-node difference of a smooth discrete field (a discretisation
//                 error that converges away with the spacing, not a free mode);
//   distortion    max cond(dX/da) over the Gauss points;
//   phase         the phase of the surface line's first Fourier mode in a, fitted by least squares.
#include <complex>
#include <vector>

#include "core/solver.h"
#include "lagrangian/label_flow.h"
#include "lagrangian/label_state.h"
#include "lagrangian/phase_fit.h"

namespace parallax {
class Checkpoint;
}

namespace parallax::lagrangian {

class Rattle;

struct Snapshot {
  double kinetic = 0, potential = 0;
  double jacobian_pointwise = 0, cauchy_error = 0, cauchy_drift = 0, weber_error = 0;
  double distortion = 0, position_error = 0, velocity_error = 0, hourglass = 0;
  double node_alternation = 0;
  double circulation_drift = 0;
  std::complex<double> surface_mode;
};

class Monitors {
 public:
  Monitors(const LabelGrid& grid, const LabelFlow& flow, ::Vec mass, bool inviscid);
  // Measures the state and updates the run's maxima (collective). `initial` fixes the references.
  void observe(const LabelState& s, const Rattle& dynamics, bool initial);
  // Measures the state without recording it (after a checkpoint is read).
  void refresh(const LabelState& s, const Rattle& dynamics);
  const Snapshot& last() const { return last_; }
  Diagnostics diagnostics(const Rattle& dynamics) const;
  void add_metrics(Metrics& m) const;
  double energy_drift() const;
  double phase_speed_error() const;
  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

 private:
  Snapshot measure(const LabelState& s, const Rattle& dynamics, bool initial);
  void element_pass(const LabelState& s, bool initial, Snapshot& out, std::vector<double>& rows);
  void node_pass(const LabelState& s, Snapshot& out, std::vector<double>& sums);

  const LabelGrid& grid_;
  const LabelFlow& flow_;
  ::Vec mass_;
  bool inviscid_;
  VecHandle d_local_, v_local_;
  std::vector<double> cauchy0_;       // J w at the owned elements' Gauss points at t = 0
  std::vector<double> circulation0_;  // per node row at t = 0
  Snapshot last_;
  double e0_ = 0, ek0_ = 0, drift_max_ = 0, violation_max_ = 0, jacobian_max_ = 0;
  double cauchy_max_ = 0, cauchy_drift_max_ = 0, weber_max_ = 0, distortion_max_ = 0;
  double hourglass_max_ = 0, circulation_max_ = 0, node_alternation_max_ = 0;
  PhaseFit phase_;  // of the surface mode
};

}  // namespace parallax::lagrangian
