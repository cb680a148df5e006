// Two MPI ranks give the metrics of one: the parallax binary run under mpirun on the wave (a
// free-surface grid split in a and b) and the periodic vortex (split in both, ending at the
// distortion bound).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/summary.h"
#include "tests/lagrangian/scene_runs.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;
using testing::scratch;

bool have_mpirun() {
  return std::system("command -v mpirun > /dev/null 2>&1") == 0;
}

// The MPI environment of this (singleton) test process is removed so that mpirun starts afresh.
Summary run_with(int ranks, const std::string& scene, const std::string& args) {
  const auto dir = scratch("mpi") / fmt::format("{}-n{}", scene, ranks);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  const std::string script = dir.string() + ".sh";
  std::ofstream(script) << fmt::format(
      "for v in $(env | grep -oE '^(OMPI|PMIX|OPAL|PRTE)_[A-Za-z0-9_]*'); do unset $v; done\n"
      "mpirun --allow-run-as-root --oversubscribe -n {} {} run {} --solver lagrangian {} --out {} "
      "--quiet --no-fields > {}.log 2>&1\n",
      ranks, PARALLAX_BINARY, case_file(scene), args, dir.string(), dir.string());
  std::system(("sh " + script).c_str());
  return read_summary(dir / "summary.json");
}

TEST(LagrangianMpi, TwoRanksGiveTheMetricsOfOne) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed";
  const Summary one = run_with(1, "gerstner-deep-period", "--level 0");
  const Summary two = run_with(2, "gerstner-deep-period", "--level 0");
  ASSERT_EQ(one.status, "ok") << one.message;
  ASSERT_EQ(two.status, "ok") << two.message;
  EXPECT_EQ(two.mpi_ranks, 2);
  EXPECT_EQ(one.steps, two.steps);
  for (const auto& [name, a] : one.metrics) {
    if (name.ends_with("_per_second")) continue;
    ASSERT_TRUE(two.metrics.count(name)) << name;
    const double b = two.metrics.at(name);
    if (std::isnan(a)) {  // not computable (say, a gauge crossing once) on both
      EXPECT_TRUE(std::isnan(b)) << name;
      continue;
    }
    if (name == "jacobian_error_max") {  // the SHAKE residual: round-off, bounded on both
      EXPECT_LE(std::max(a, b), 1e-11);
      continue;
    }
    EXPECT_NEAR(a, b, 1e-8 * std::max(std::abs(a), std::abs(b))) << name;
  }
}

TEST(LagrangianMpi, TwoRanksStopAtTheSameDistortion) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed";
  const Summary one = run_with(1, "taylor-green-2d", "--level 0");
  const Summary two = run_with(2, "taylor-green-2d", "--level 0");
  EXPECT_EQ(one.status, "unstable");
  EXPECT_EQ(two.status, "unstable");
  EXPECT_EQ(one.steps, two.steps);
  EXPECT_NEAR(one.time, two.time, 1e-12);
  EXPECT_EQ(one.message, two.message);
}

}  // namespace
}  // namespace parallax::lagrangian
