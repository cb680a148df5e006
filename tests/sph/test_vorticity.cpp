// The SPH enstrophy (sph/vorticity.h): the renormalised kernel curl of the 2D Taylor–Green vortex
// on the lattice it starts on, against <w^2>/2 = (U k)^2 / 2, converging at the kernel smoothing's
// second order as the lattice refines (h / dx fixed).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/sph/rig.h"

namespace parallax::sph {
namespace {

double lattice_enstrophy(int n) {
  test::Rig r = test::make_rig(test::periodic_box(n, 1.0));
  r.system->equation_of_state();
  return r.dynamics->interactions().enstrophy(*r.system);
}

TEST(SphVorticity, TaylorGreenEnstrophyOnTheLattice) {
  const double k = 2.0 * std::numbers::pi, exact = 0.5 * k * k;
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    errors.push_back(std::abs(lattice_enstrophy(n) / exact - 1.0));
    std::printf("%d^2 particles: enstrophy error %.2e\n", n, errors.back());
  }
  // Measured 0.136, 0.0358, 0.00905: orders 1.93 and 1.98.
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.2);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 2.0, 0.2);
}

}  // namespace
}  // namespace parallax::sph
