// A run stopped at a checkpoint and restarted ends in the same state as an uninterrupted one.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/run.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"

namespace parallax {
namespace {

RunResult run_dam_break(const std::filesystem::path& dir, std::optional<long> stop, bool restart) {
  const std::string file = std::string(PARALLAX_SOURCE_DIR) + "/validation/cases/dam-break-2d.yaml";
  const Scene scene = load_scene_file(
      file, {"solvers.sph.levels=[{spacing: 0.05}]", "time.end=0.08", "output.interval=0.04"});
  auto solver = make_solver("sph");
  RunOptions o;
  o.out_dir = dir;
  o.progress = o.header = false;
  o.write_fields = false;
  o.stop_after_steps = stop;
  o.restart = restart;
  o.run_metrics = run_metrics;
  return run(scene, *solver, o);
}

TEST(SphRestart, RestartedRunEqualsUninterruptedOne) {
  const auto root = std::filesystem::temp_directory_path() / "parallax-test-sph" / "restart";
  std::filesystem::remove_all(root);
  const RunResult whole = run_dam_break(root / "whole", std::nullopt, false);
  ASSERT_EQ(whole.summary.status, "ok") << whole.summary.message;
  const RunResult first = run_dam_break(root / "split", whole.summary.steps / 2, false);
  EXPECT_EQ(first.summary.status, "stopped");
  const RunResult second = run_dam_break(root / "split", std::nullopt, true);
  ASSERT_EQ(second.summary.status, "ok") << second.summary.message;
  EXPECT_EQ(second.summary.steps, whole.summary.steps);
  for (const char* m : {"kinetic_energy", "max_velocity", "density_error_max"}) {
    const double a = whole.summary.metrics.at(m), b = second.summary.metrics.at(m);
    EXPECT_NEAR(a, b, 1e-14 * std::abs(a)) << m;
  }
}

}  // namespace
}  // namespace parallax
