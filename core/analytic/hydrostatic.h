#pragma once
// A fluid at rest under gravity filling a tank to depth H: u = 0, p = rho g (H - y) below the
// surface.
#include "core/analytic/exact_flow.h"

namespace parallax {

class Hydrostatic : public ExactFlow {
 public:
  Hydrostatic(double density, double gravity, double floor, double depth)
      : rho_(density), g_(gravity), floor_(floor), depth_(depth) {}
  static Hydrostatic from_scene(const Scene& scene);
  Vec velocity(const Vec&, double) const override { return Vec::Zero(); }
  double pressure(const Vec& x, double) const override {
    return rho_ * g_ * (depth_ - (x[1] - floor_));
  }
  bool in_fluid(const Vec& x, double) const override { return x[1] - floor_ <= depth_; }
  double depth() const { return depth_; }
  std::string describe() const override {
    return fmt::format("hydrostatic rest, depth {:g} m, p = rho g (H - y), rho g = {:g} Pa/m",
                       depth_, rho_ * g_);
  }

 private:
  double rho_, g_, floor_, depth_;
};

}  // namespace parallax
