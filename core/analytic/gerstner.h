#pragma once
// Gerstner's deep-water wave (Gerstner 1802; seed notes §10.1), exact for the Euler equations with
// gravity. Labels (a, b), b <= 0, surface b = 0, theta = k a - omega t, omega^2 = g k:
//   X = a - A e^{kb} sin theta,  Y = b + A e^{kb} cos theta;
//   J = 1 - (kA)^2 e^{2kb} (time-independent); vorticity 2 omega (kA)^2 e^{2kb} / J;
//   Cauchy invariant J * vorticity = 2 omega (kA)^2 e^{2kb};
//   p - p_atm = -rho g b + (rho g k A^2 / 2)(e^{2kb} - 1), constant along b = const (isobars).
// Each label moves on a circle of radius A e^{kb}; the Lagrangian-mean drift is zero. The Eulerian
// velocity needs the labels of a point, found by a 2D Newton solve (the map is one-to-one for kA <
// 1).
#include <array>

#include "core/analytic/exact_flow.h"

namespace parallax {

class Gerstner : public ExactFlow {
 public:
  Gerstner(double wavelength, double steepness, double gravity, double density, double x_origin);
  static Gerstner from_scene(const Scene& scene);

  double k() const { return k_; }
  double amplitude() const { return amp_; }
  double omega() const { return omega_; }
  double period() const;
  double phase_speed() const { return omega_ / k_; }
  std::string describe() const override {
    return fmt::format(
        "Gerstner's trochoidal wave, k = {:.4g} 1/m, A = {:.4g} m, omega = {:.4g} 1/s", k_, amp_,
        omega_);
  }

  // Label space.
  Vec position(double a, double b, double t) const;
  Vec label_velocity(double a, double b, double t) const;
  Vec label_acceleration(double a, double b, double t) const;
  double jacobian(double b) const;
  double vorticity(double b) const;
  double cauchy_invariant(double b) const;
  double label_pressure(double b) const;  // gauge
  double orbit_radius(double b) const { return amp_ * std::exp(k_ * b); }
  // Weber's integral u . dX/da_j = w_j(a) + d(phi)/da_j, with w = (-omega k A^2 e^{2kb}, 0).
  double weber_w(double b) const;
  // Equal-volume relabelling for uniform particles or J = 1 labels: b~ = b - (kA^2/2)(e^{2kb} - 1).
  double relabel(double b) const;
  double unrelabel(double b_tilde) const;  // its inverse by Newton

  // Eulerian view.
  std::array<double, 2> labels_at(const Vec& x, double t) const;
  Vec velocity(const Vec& x, double t) const override;
  double pressure(const Vec& x, double t) const override;
  bool in_fluid(const Vec& x, double t) const override;
  double surface_elevation(double x, double t) const;
  // Kinetic energy per unit depth of the labels a in a strip of `width`, b from `bottom` (< 0) to
  // the surface: (rho/2) width (omega A)^2 [(1 - e^{2kb0})/(2k) - (kA)^2 (1 - e^{4kb0})/(4k)],
  // the integral of |u|^2 = (omega A e^{kb})^2 over dx dy = J da db. Time-independent.
  double kinetic_energy(double width, double bottom) const;
  // The Eulerian mean current at depth y below the troughs, averaged over x numerically.
  double mean_current(double y, double t, int samples = 256) const;

 private:
  double k_, amp_, omega_, g_, rho_, x0_;
};

}  // namespace parallax
