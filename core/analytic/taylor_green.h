#pragma once
// The decaying Taylor–Green vortex on a periodic box (an exact solution of the 2D Navier–Stokes
// equations): u = -U cos kx sin ky F(t), v = U sin kx cos ky F(t), F = exp(-2 nu k^2 t),
// p = -(rho U^2 / 4)(cos 2kx + cos 2ky) F^2.
#include "core/analytic/exact_flow.h"

namespace parallax {

class TaylorGreen : public ExactFlow {
 public:
  TaylorGreen(double velocity, double wavelength, double viscosity, double density, Vec origin);
  static TaylorGreen from_scene(const Scene& scene);
  Vec velocity(const Vec& x, double t) const override;
  double pressure(const Vec& x, double t) const override;
  double decay(double t) const;  // F(t)
  // Kinetic energy per unit depth of a box of `area`: rho U^2 area F^2 / 4.
  double kinetic_energy(double area, double t) const;
  double wavenumber() const { return k_; }
  double peak_speed(double t) const { return u0_ * decay(t); }  // max |u|, U F(t)
  std::string describe() const override {
    return fmt::format(
        "Taylor–Green vortex, U = {:g} m/s, k = {:g} 1/m, decaying as "
        "exp(-2 nu k^2 t), nu = {:g} m^2/s",
        u0_, k_, nu_);
  }

 private:
  double u0_, k_, nu_, rho_;
  Vec origin_;
};

// Brachet's 3D Taylor–Green vortex at t = 0 (Brachet et al. 1983), the flow every solver starts
// from: u = U sin kx cos ky cos kz, v = -U cos kx sin ky cos kz, w = 0 about the box's lower
// corner, and its pressure p = rho U^2 / 16 (cos 2kx + cos 2ky)(cos 2kz + 2) (mean zero).
Vec taylor_green_3d_velocity(const TaylorGreen3DState& s, const Domain& d, const Vec& x);
double taylor_green_3d_pressure(const TaylorGreen3DState& s, const Domain& d, double density,
                                const Vec& x);

}  // namespace parallax
