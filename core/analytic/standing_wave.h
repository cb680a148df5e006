#pragma once
// Prosperetti's initial-value solution for a small standing wave on the interface between two
// viscous fluids of the same kinematic viscosity nu, the heavier one below (Prosperetti 1981, Phys.
// Fluids 24:1217, "Motion of two superposed viscous fluids"; the free-surface test of Gerris and
// Basilisk). The interface starts at rest as a0 cos(kx); its amplitude is
//   a(t) / a0 = 4 (1 - 4 beta) nu^2 k^4 / (8 (1 - 4 beta) nu^2 k^4 + w0^2) erfc(sqrt(nu k^2 t))
//             + sum_i z_i w0^2 / (Z_i (z_i^2 - nu k^2)) exp((z_i^2 - nu k^2) t) erfc(z_i sqrt(t)),
// z_i the roots of z^4 - 4 beta (k^2 nu)^(1/2) z^3 + 2 (1 - 6 beta) k^2 nu z^2
//                    + 4 (1 - 3 beta) (k^2 nu)^(3/2) z + (1 - 4 beta) nu^2 k^4 + w0^2 = 0,
// Z_i = prod_{j != i} (z_j - z_i), beta = rho_l rho_u / (rho_l + rho_u)^2 and the inviscid
// frequency w0^2 = ((rho_l - rho_u) g k + sigma k^3) / (rho_l + rho_u). A free surface is
// rho_u = 0 (beta = 0). exp(z^2 t) erfc(z sqrt t) is evaluated as the Faddeeva function
// w(i z sqrt t), which neither overflows nor cancels for the roots of either sign.
#include <array>
#include <complex>

namespace parallax {

// The Faddeeva function w(z) = exp(-z^2) erfc(-i z) (Weideman 1994, SIAM J. Numer. Anal.
// 31:1497: a rational series of 32 terms in the upper half plane, the reflection
// w(z) = 2 exp(-z^2) - w(-z) below it); relative error about 1e-13.
std::complex<double> faddeeva(std::complex<double> z);
// erfc of a complex argument, exp(-z^2) w(i z).
std::complex<double> erfc(std::complex<double> z);

class ViscousStandingWave {
 public:
  ViscousStandingWave(double wavenumber, double viscosity, double rho_lower, double rho_upper,
                      double gravity, double surface_tension = 0.0);
  // a(t) / a0.
  double amplitude(double t) const;
  double frequency() const { return std::sqrt(w0_squared_); }  // w0 (rad/s)
  const std::array<std::complex<double>, 4>& roots() const { return z_; }

 private:
  double k_, nu_, beta_, w0_squared_;
  std::array<std::complex<double>, 4> z_, weight_;  // the roots, z_i w0^2 / (Z_i (z_i^2 - nu k^2))
};

}  // namespace parallax
