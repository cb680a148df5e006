// Metrics computed from a run's monitor.csv: one that cannot be computed is NaN, never 0 or the
// largest of the points that could be.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "core/analytic/gerstner.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"

namespace parallax {
namespace {

Scene case_scene(const std::string& name) {
  return load_scene_file(std::filesystem::path(PARALLAX_SOURCE_DIR) / "validation" / "cases" /
                         (name + ".yaml"));
}

// A monitor.csv of t, step, dt, kinetic_energy and one more column, read back as a run's log.
MonitorLog record(const std::string& name, const std::string& column, double end, double dt,
                  const std::function<double(double)>& value) {
  const auto dir = std::filesystem::temp_directory_path() / "parallax-test-run-metrics";
  std::filesystem::create_directories(dir);
  const auto csv = dir / (name + ".csv");
  {
    std::ofstream out(csv);
    out << "t,step,dt,kinetic_energy," << column << "\n";
    out.precision(17);
    const long steps = std::lround(end / dt);
    for (long i = 0; i <= steps; ++i) {
      const double t = i * dt;
      out << t << "," << i << "," << dt << ",1," << value(t) << "\n";
    }
  }
  return MonitorLog(csv, true, 1e300);
}

TEST(RunMetrics, GaugeWithOneCrossingGivesNanPhaseSpeedError) {
  const Scene s = case_scene("gerstner-deep");
  const Gerstner wave = Gerstner::from_scene(s);
  // A rising gauge crosses its mean once: no period can be measured.
  Metrics m;
  gerstner_gauges(s, record("one-crossing", "gauge_middle", 0.5, 0.01, [](double t) { return t; }),
                  m);
  ASSERT_TRUE(m.count("phase_speed_error"));
  EXPECT_TRUE(std::isnan(m.at("phase_speed_error")));
  // The exact surface over three periods: a period, and an error near zero.
  Metrics exact;
  gerstner_gauges(s,
                  record("exact", "gauge_middle", 3 * wave.period(), wave.period() / 200,
                         [&](double t) { return wave.surface_elevation(0.5, t); }),
                  exact);
  EXPECT_LT(exact.at("phase_speed_error"), 1e-4);
  EXPECT_LT(exact.at("surface_elevation_error"), 1e-12);
}

TEST(RunMetrics, GerstnerInstabilityOnlyWhereTheAnalysisHolds) {
  Scene s = case_scene("gerstner-deep");
  const Gerstner wave = Gerstner::from_scene(s);
  auto& w = std::get<GerstnerState>(s.initial);
  w.steepness = 0.9;
  Metrics m;
  gerstner_linear_instability(s, 0.5, m);
  // The finite-difference analysis on 96 x 96 (lagrangian/README.md): 16.2276 1/s at kA = 0.9.
  ASSERT_TRUE(m.count("linear_instability_rate"));
  EXPECT_NEAR(m.at("linear_instability_rate"), 16.2276, 1e-3);
  EXPECT_NEAR(m.at("linear_instability_efolds"), 0.5 * m.at("linear_instability_rate"), 1e-12);
  EXPECT_NEAR(m.at("linear_instability_rate") / wave.omega(), 2.0669, 1e-4);
  // A steepness between rows: nothing (the rows are different modes, not a curve).
  w.steepness = 0.85;
  Metrics between;
  gerstner_linear_instability(s, 0.5, between);
  EXPECT_FALSE(between.count("linear_instability_rate"));
  // kA = 0.3 is the bottom line's mode: known only at the analysed depth.
  w.steepness = 0.3;
  Metrics analysed;
  gerstner_linear_instability(s, 1.0, analysed);
  EXPECT_TRUE(analysed.count("linear_instability_rate"));
  Scene deeper = s;
  deeper.domain.lo[1] = -2.0;
  Metrics deep;
  gerstner_linear_instability(deeper, 1.0, deep);
  EXPECT_FALSE(deep.count("linear_instability_rate"));
  // The crest mode does not depend on the depth; two wavelengths in the box admit subharmonics.
  std::get<GerstnerState>(deeper.initial).steepness = 0.9;
  Metrics deep_crest;
  gerstner_linear_instability(deeper, 1.0, deep_crest);
  EXPECT_TRUE(deep_crest.count("linear_instability_rate"));
  deeper.domain.hi[0] = 2.0;
  Metrics two_waves;
  gerstner_linear_instability(deeper, 1.0, two_waves);
  EXPECT_FALSE(two_waves.count("linear_instability_rate"));
}

TEST(RunMetrics, FrontRecordShorterThanTheReferenceIsNotFinite) {
  const Scene s = case_scene("dam-break-2d");
  // Stops at T = t sqrt(2 g / L) = 0.89, short of the reference's T = 2.5.
  Metrics m;
  dam_break_front(
      s, record("short-front", "front_position", 0.2, 0.005, [](double) { return 1.0; }), m);
  ASSERT_TRUE(m.count("front_position_error_max"));
  EXPECT_FALSE(std::isfinite(m.at("front_position_error_max")));
  // The same record to the scene's end (T = 2.7) reaches every reference point.
  Metrics full;
  dam_break_front(s, record("full-front", "front_position", 0.6, 0.005, [](double) { return 1.0; }),
                  full);
  EXPECT_TRUE(std::isfinite(full.at("front_position_error_max")));
}

}  // namespace
}  // namespace parallax
