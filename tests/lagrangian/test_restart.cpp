// A run stopped and restarted from its checkpoint ends with the metrics of an uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>

#include "core/run.h"
#include "tests/lagrangian/scene_runs.h"
#include "validation/run_metrics.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;
using testing::expect_restart_matches;
using testing::scratch;

TEST(LagrangianRestart, ARestartedRunEqualsAnUninterruptedOne) {
  expect_restart_matches(load_scene_file(case_file("gerstner-deep-period")), "q2", 333, 1e-12);
}

}  // namespace
}  // namespace parallax::lagrangian
