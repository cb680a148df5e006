#pragma once
// The validation scenes run with the lagrangian solver (tests/scene_checks.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/run.h"
#include "tests/scene_checks.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"

namespace parallax::lagrangian::testing {

using scene_testing::case_file;

inline std::filesystem::path scratch(const std::string& name) {
  return scene_testing::scratch("lagrangian", name);
}

inline std::vector<LevelRun> expect_checks_pass(const std::string& name,
                                                const std::vector<int>& levels,
                                                const std::vector<std::string>& overrides = {}) {
  return scene_testing::expect_checks_pass("lagrangian", name, levels, overrides);
}

// A quiet run of the lagrangian solver into scratch(dir): stopped after `stop` steps, or continued
// from the checkpoint there (`restart`).
inline RunResult run_to(const Scene& scene, const std::string& dir, std::optional<long> stop,
                        bool restart) {
  auto solver = parallax::make_solver("lagrangian");
  RunOptions o;
  o.out_dir = scratch(dir);
  o.progress = o.header = o.write_fields = false;
  o.stop_after_steps = stop;
  o.restart = restart;
  o.run_metrics = run_metrics;
  return run(scene, *solver, o);
}

// Runs `scene` whole into scratch(name + "-whole"), and stopped after `stop` steps then restarted
// into scratch(name + "-halves"); expects the same steps and every metric (but the per-second
// rates and `skip`) within `tolerance` times max(1, |value|).
inline void expect_restart_matches(const Scene& scene, const std::string& name, long stop,
                                   double tolerance, const std::vector<std::string>& skip = {}) {
  std::filesystem::remove_all(scratch(name + "-whole"));
  std::filesystem::remove_all(scratch(name + "-halves"));
  const RunResult whole = run_to(scene, name + "-whole", std::nullopt, false);
  const RunResult first = run_to(scene, name + "-halves", stop, false);
  EXPECT_EQ(first.summary.status, "stopped");  // "stopped after step <stop> as asked"
  const RunResult second = run_to(scene, name + "-halves", std::nullopt, true);
  ASSERT_EQ(whole.summary.status, "ok") << whole.summary.message;
  ASSERT_EQ(second.summary.status, "ok") << second.summary.message;
  EXPECT_EQ(whole.summary.steps, second.summary.steps);
  for (const auto& [metric, a] : whole.summary.metrics) {
    if (metric.ends_with("_per_second") ||
        std::find(skip.begin(), skip.end(), metric) != skip.end()) {
      continue;
    }
    ASSERT_TRUE(second.summary.metrics.count(metric)) << metric;
    // A metric the run cannot compute (NaN) must be NaN after the restart too.
    if (std::isnan(a)) {
      EXPECT_TRUE(std::isnan(second.summary.metrics.at(metric))) << metric;
      continue;
    }
    EXPECT_NEAR(a, second.summary.metrics.at(metric), tolerance * std::max(1.0, std::abs(a)))
        << metric;
  }
}

}  // namespace parallax::lagrangian::testing
