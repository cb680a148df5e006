#pragma once
// Plane Poiseuille flow driven by a uniform body force a between no-slip walls y = 0 and y = H,
// started from rest: u(y, t) = a y (H - y) / (2 nu) - sum_{n odd} 4 a H^2 / (nu pi^3 n^3)
// sin(n pi y / H) exp(-n^2 pi^2 nu t / H^2); v = 0; the gauge pressure is uniform (zero).
#include "core/analytic/exact_flow.h"

namespace parallax {

class Poiseuille : public ExactFlow {
 public:
  Poiseuille(double force, double viscosity, double y_bottom, double height);
  static Poiseuille from_scene(const Scene& scene);
  Vec velocity(const Vec& x, double t) const override;
  double pressure(const Vec&, double) const override { return 0.0; }
  double steady(double y) const;  // the parabola
  double peak_velocity() const { return force_ * height_ * height_ / (8.0 * nu_); }
  std::string describe() const override {
    return fmt::format(
        "plane Poiseuille flow from rest, a = {:g} m/s^2, nu = {:g} m^2/s, H = {:g} m", force_, nu_,
        height_);
  }

 private:
  double force_, nu_, y0_, height_;
};

}  // namespace parallax
