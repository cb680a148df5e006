// The von Neumann analysis of AB2 convection with Crank–Nicolson diffusion (eulerian/von_neumann.h)
// against what is known of the two schemes apart.
#include <gtest/gtest.h>

#include <cmath>

#include "eulerian/von_neumann.h"

namespace parallax::eulerian {
namespace {

TEST(VonNeumann, InviscidAb2GrowsAsCourantToTheFourthOverFour) {
  // AB2 on z = i c: |G| = 1 + c^4 / 4 + O(c^6), the worst mode at theta = pi/2.
  for (double c : {0.02, 0.05, 0.1}) {
    const double growth = ab2_cn_amplification(c, INFINITY) - 1.0;
    EXPECT_NEAR(growth / (std::pow(c, 4) / 4.0), 1.0, 0.03) << c;
  }
  // Strictly unstable at any step: the limit is where c^4/4 reaches the round-off allowance 1e-12.
  EXPECT_NEAR(ab2_cn_courant_limit(INFINITY), std::pow(4e-12, 0.25), 1e-5);
}

TEST(VonNeumann, DiffusionAloneIsUnconditionallyStableAndDampsTheGridScale) {
  // C = 0 would be pure CN: |G| <= 1; a tiny C with strong damping stays below 1.
  EXPECT_LE(ab2_cn_amplification(1e-8, 1e-3), 1.0 + 1e-12);
}

TEST(VonNeumann, TheLimitFallsWithTheCellReynoldsNumber) {
  double previous = INFINITY;
  for (double re : {0.5, 1.0, 4.0, 16.0, 100.0, 1000.0}) {
    const double limit = ab2_cn_courant_limit(re);
    EXPECT_LT(limit, previous) << re;
    // At the limit the worst mode is neutral; a little above it grows.
    EXPECT_LE(ab2_cn_amplification(limit, re), 1.0 + 1e-12) << re;
    EXPECT_GT(ab2_cn_amplification(limit * 1.01, re), 1.0 + 1e-12) << re;
    previous = limit;
  }
  // Growth C^4/4 balanced by damping ~ C/Re_h at the worst modes: C* ~ Re_h^(-1/3) at large Re_h.
  const double slope =
      std::log(ab2_cn_courant_limit(1e4) / ab2_cn_courant_limit(1e3)) / std::log(10.0);
  EXPECT_NEAR(slope, -1.0 / 3.0, 0.05);
}

TEST(VonNeumann, TheRunLimitIsWhereRoundOffGrowsToTheFlowsSize) {
  for (double re : {16.0, 312.0, static_cast<double>(INFINITY)}) {
    for (double rate_time : {100.0, 1000.0}) {
      const double c = ab2_cn_run_limit(re, rate_time);
      ASSERT_LT(c, 4.0) << re;
      EXPECT_GE(c, ab2_cn_courant_limit(re)) << re;
      // Over the run's rate_time / c steps the worst mode grows e^38.
      EXPECT_NEAR(rate_time / c * std::log(ab2_cn_amplification(c, re)), 38.0, 0.05) << re;
    }
    // A longer run shows the growth at a smaller Courant number.
    EXPECT_LT(ab2_cn_run_limit(re, 1000.0), ab2_cn_run_limit(re, 100.0)) << re;
  }
}

}  // namespace
}  // namespace parallax::eulerian
