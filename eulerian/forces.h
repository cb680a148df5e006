#pragma once
// Forces on a body and the probes of the DFG benchmark, measured two independent ways:
//
//   surface integral   F = rho int_S [-p n + nu (du_t/dn) t] dS on the circle (n out of the body,
//                      t = (n_y, -n_x)), from the wall pressure and the wall shear: at each wall
//                      point a quadratic in the plane is fitted by weighted least squares to the
//                      fluid values within 3 cells (pressure; each velocity component with u = 0 on
//                      the wall arc nearby) and evaluated or differentiated there;
//   momentum balance   F = rho { oint_B [sigma n - u (u . n)] dS - d/dt int_B u dV } over a box B
//                      around the body, sigma = -p I + nu (grad u + grad u^T), the surface terms
//                      by Gauss quadrature of the interpolated fields, the volume term by the
//                      control volumes' overlap with the box and BDF2 in time.
// Coefficients c = 2 F / (rho U^2 L) per unit span with the scene's reference velocity and length
// (core/scales.h). The pressure, computed at t - dt/2, is taken at t as p + phi / 2.
//
// The fields near the body are copied into a window that every rank holds (one all-reduce), so
// the measurement is the same on any number of ranks.
#include <string>
#include <vector>

#include "core/checkpoint.h"
#include "core/force_series.h"
#include "core/scene.h"
#include "eulerian/layout.h"

namespace parallax::eulerian {

// The momentum balance is the measurement of record: it reads the fields a radius off the wall,
// away from the immersed boundary's local errors (on DFG 2D-1 its drag is within 0.06% of the
// reference from 16 cells per diameter on), while the surface integral depends on the wall
// gradients, which a sharp immersed boundary gives at first order (their difference falls with
// the spacing: 6.5%, 3.2%, 0.6% at 16, 32, 64 cells per diameter).
using parallax::ForceRecord;  // core/force_series.h: drag, lift: the momentum balance

class BodyForces {
 public:
  // `box_margin`: the momentum-balance box reaches this many diameters beyond the body.
  BodyForces(const Scene& scene, const Layout& layout, const Body& body, double box_margin);

  // Collective. u: the owned face velocities at t; p: the kinematic pressure at t - dt / 2 and
  // phi its last increment.
  ForceRecord measure(PetscVec u, PetscVec p, PetscVec phi, double t);
  // Collective: reads the fields into the window only (after a restart).
  void refresh(PetscVec u, PetscVec p, PetscVec phi) { gather(u, p, phi); }
  // The wake's recirculation length behind the body along the line through its centre, from the
  // last measured state: x_r - (x_c + R), where u_x turns positive again (0 without a wake).
  double recirculation_length() const;
  const Body& body() const { return body_; }
  const std::vector<double>& box() const { return box_; }  // lo_x, lo_y, hi_x, hi_y

  void save(Checkpoint& c, const std::string& prefix) const;
  void load(const Checkpoint& c, const std::string& prefix);

 private:
  struct Sample {
    double value = 0.0, dx = 0.0, dy = 0.0;
  };
  void gather(PetscVec u, PetscVec p, PetscVec phi);
  Sample interpolate(int field, double x, double y) const;  // field 0, 1: u, v; 2: pressure at t
  double wall_spacing(double x, double y) const;
  // The weighted least-squares quadratic of a field about a wall point: value and gradient there.
  Sample wall_fit(int field, double angle) const;
  double wall_pressure(double angle) const { return wall_fit(2, angle).value; }
  double box_momentum(int d) const;

  const Layout& layout_;
  Body body_;
  double rho_, nu_, scale_;  // scale_: 2 / (rho U^2 L) times rho, for kinematic forces
  std::vector<double> box_;
  std::array<int, 2> lo_{}, hi_{};                        // the window's cells [lo, hi)
  std::array<std::vector<double>, 3> nodes_x_, nodes_y_;  // u, v, p node coordinates
  std::array<std::vector<double>, 3> field_;              // u, v, p at t on the window
  // The box momentum at the two previous measurements, for BDF2.
  std::vector<double> history_t_;
  std::vector<std::array<double, 2>> history_m_;
};

}  // namespace parallax::eulerian
