#pragma once
// The force on a body, measured two ways (2D circles):
//   momentum exchange, the record: the fluid particles' pair forces on the body's boundary
//     particles, F = -sum_a m_a F_a^body, F_a^body the part of du_a/dt due to them (kept apart
//     by the momentum sweep, sph/momentum.h), at the momentum sweep's time;
//   surface integral, independent of the pair forces: F = oint (-p n + mu du_t/dn t) dS on the
//     circle, n its outward normal, t = e_theta, from the fluid's Shepard-interpolated state
//     (sph/interpolation.h FluidState) at s1 = 1.5 dx and s2 = 3 dx off the wall along n: p
//     extrapolated linearly to the wall, du_t/dn from u_t(s) = a s + b s^2 with the no-slip
//     u_t(0) = 0, a = (u1 s2^2 - u2 s1^2) / (s1 s2 (s2 - s1)).
// Coefficients 2 F / (rho U^2 D) with the scene's coefficient velocity U and length D;
// pressure_difference = p(front) - p(back), the wall pressures at theta = pi and 0. Also the
// wake's recirculation length along the line through the centre, and a check that no fluid
// particle crossed into a body (r < R - dx/2, past the first boundary layer): the run stops
// `unstable` at the first.
#include <vector>

#include "core/checkpoint.h"
#include "core/force_series.h"
#include "core/scene.h"
#include "sph/interactions.h"
#include "sph/system.h"

namespace parallax::sph {

class BodyForces {
 public:
  BodyForces(const Scene& scene, const Settings& settings, const Body& body);
  const Body& body() const { return body_; }
  // The record at the system's time (needs the equation of state's p and V).
  ForceRecord measure(const System& s, const Interactions& interactions) const;
  // Adds the current u_x on the line through the centre behind the body (5 D, spacing dx/4) to
  // its running mean (a steady scene's last quarter: the mean, not one noisy sample of it).
  void sample_wake(const System& s, const Interactions& interactions);
  // From the mean profile: x_r - (x_c + R), x_r where u_x turns positive again after its most
  // negative value behind the body (0 without a recirculation; NaN without samples, or when it
  // does not turn within 5 D).
  double recirculation_length() const;
  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

 private:
  const Scene& scene_;
  Settings settings_;
  Body body_;
  int count_ = 0;  // points on the circle
  double coefficient_ = 0.0;
  std::vector<Vec> wake_points_;
  std::vector<double> wake_sum_;
  long wake_samples_ = 0;
};

// Throws SolverUnstable when a fluid particle is inside a body past its first boundary layer.
void check_no_crossing(const Scene& scene, const System& s);

}  // namespace parallax::sph
