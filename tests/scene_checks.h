#pragma once
// Running a validation scene with one solver and judging the scene's own checks (the tolerances
// live next to their references in validation/cases/*.yaml). A check marked `open` (a target not
// met yet) is judged and printed but does not fail the test, as in the report.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "validation/checks.h"
#include "validation/registry.h"

namespace parallax::scene_testing {

inline std::string case_file(const std::string& name) {
  return std::string(PARALLAX_SOURCE_DIR) + "/validation/cases/" + name + ".yaml";
}

inline std::filesystem::path scratch(const std::string& solver, const std::string& name) {
  return std::filesystem::temp_directory_path() / ("parallax-test-" + solver) / name;
}

// Runs the levels and expects every check of `solver` in the scene that these levels cover to
// pass (a missing or NaN metric fails); returns the runs for further expectations.
inline std::vector<LevelRun> expect_checks_pass(const std::string& solver, const std::string& name,
                                                const std::vector<int>& levels,
                                                const std::vector<std::string>& overrides = {}) {
  const Scene scene = load_scene_file(case_file(name), overrides);
  const auto runs = run_levels(scene, solver, levels, scratch(solver, name));
  RunPlan plan;
  for (const auto& r : runs) {
    EXPECT_EQ(r.summary.status, expected_status(scene, solver))
        << name << " level " << r.level << ": " << r.summary.message;
    plan[solver].push_back(r.level);
  }
  int judged = 0;
  for (const auto& o : judge_checks(scene, {{solver, runs}}, plan)) {
    if (o.verdict() == CheckOutcome::Verdict::not_run) continue;
    ++judged;
    const bool open = !o.check.open.empty();
    std::printf("  %s: %s (%s) %s%s\n", name.c_str(), o.verdict_text(),
                check_kind_name(o.check.kind), o.detail.c_str(),
                open ? (" [" + o.check.open + "]").c_str() : "");
    EXPECT_NE(o.verdict(), CheckOutcome::Verdict::fail)
        << name << ": " << o.check.about << ": " << o.detail;
  }
  EXPECT_GT(judged, 0) << name << ": no check of the scene applies to these levels";
  return runs;
}

}  // namespace parallax::scene_testing
