// The force statistics every solver shares (core/force_series.h): the periodic part of a shedding
// force is found through noise that would set the raw extremes and crossings, and a steady
// scene's values are the means over its last quarter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/force_series.h"
#include "core/scene.h"

namespace parallax {
namespace {

Scene dfg_like(double statistics_from) {
  Scene s;
  s.reference.velocity = 1.0;
  s.reference.length = 0.1;
  s.time.end = 8.0;
  s.monitor.statistics_from = statistics_from;
  return s;
}

// Lift 1.0 sin(w t) + 0.05 sin(3 w t), drag 3.2 + 0.03 cos(2 w t) at St = 0.3 (3 Hz), sampled
// every 1e-3 s over [0, 8], plus noise at 43 Hz and a random part.
std::vector<ForceRecord> shedding(double noise) {
  std::mt19937 gen(7);
  std::normal_distribution<double> random(0.0, 1.0);
  std::vector<ForceRecord> s;
  const double w = 2.0 * M_PI * 3.0;
  for (int k = 0; k <= 8000; ++k) {
    const double t = 1e-3 * k;
    ForceRecord r;
    r.t = t;
    r.lift = std::sin(w * t) + 0.05 * std::sin(3 * w * t) +
             noise * (std::sin(2 * M_PI * 43.0 * t) + 0.5 * random(gen));
    r.drag = 3.2 + 0.03 * std::cos(2 * w * t) + noise * std::cos(2 * M_PI * 37.0 * t);
    r.lift_surface = r.lift, r.drag_surface = r.drag;
    s.push_back(r);
  }
  return s;
}

// The extremes of the noise-free signals, on a fine grid.
double lift_extreme(double sign) {
  double best = -INFINITY;
  for (int i = 0; i < 100000; ++i) {
    const double t = i / (100000 * 3.0), w = 2.0 * M_PI * 3.0;
    best = std::max(best, sign * (std::sin(w * t) + 0.05 * std::sin(3 * w * t)));
  }
  return sign * best;
}

TEST(ForceSeries, PeriodicPartOfACleanRecordHasItsExtremes) {
  Metrics m;
  add_force_metrics(dfg_like(5.0), shedding(0.0), m);
  EXPECT_NEAR(m.at("strouhal_number"), 0.3, 1e-7);
  EXPECT_NEAR(m.at("lift_coefficient_max"), lift_extreme(1.0), 1e-6);
  EXPECT_NEAR(m.at("lift_coefficient_min"), lift_extreme(-1.0), 1e-6);
  EXPECT_NEAR(m.at("drag_coefficient_max"), 3.23, 1e-6);
  EXPECT_NEAR(m.at("drag_coefficient_min"), 3.17, 1e-6);
}

TEST(ForceSeries, PeriodicPartIsFoundThroughNoise) {
  // Noise of 0.3 (a third of the lift's amplitude): the raw maximum is off by ~0.6.
  const auto s = shedding(0.3);
  double raw = -INFINITY;
  for (const auto& r : s) {
    if (r.t >= 5.0) raw = std::max(raw, r.lift);
  }
  EXPECT_GT(raw - lift_extreme(1.0), 0.3);
  Metrics m;
  add_force_metrics(dfg_like(5.0), s, m);
  EXPECT_NEAR(m.at("strouhal_number"), 0.3, 0.3 * 1e-3);
  EXPECT_NEAR(m.at("lift_coefficient_max"), lift_extreme(1.0), 0.02);
  EXPECT_NEAR(m.at("drag_coefficient_max"), 3.23, 0.01);
}

TEST(ForceSeries, SteadySceneTakesTheMeanOfItsLastQuarter) {
  std::vector<ForceRecord> s;
  for (int k = 0; k <= 1000; ++k) {
    ForceRecord r;
    r.t = 0.01 * k;
    r.drag = 5.58 + 0.1 * std::sin(2 * M_PI * 7.0 * r.t) + (r.t < 5.0 ? 1.0 : 0.0);
    r.drag_surface = r.drag;
    r.pressure_difference = 0.1175;
    s.push_back(r);
  }
  Metrics m;
  EXPECT_TRUE(add_force_metrics(dfg_like(0.0), s, m));
  EXPECT_NEAR(m.at("drag_coefficient"), 5.58, 2e-3);
  EXPECT_NEAR(m.at("drag_coefficient_noise"), 0.1 / std::sqrt(2.0) / 5.58, 2e-3);
  EXPECT_LT(m.at("drag_coefficient_change"), 1e-3);
  EXPECT_EQ(m.count("strouhal_number"), 0u);
}

}  // namespace
}  // namespace parallax
