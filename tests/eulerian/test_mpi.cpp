// Two MPI ranks give the same summary.json metrics as one: the parallax binary run under mpirun.
// A checkpoint written on 2 ranks continues on 1, and one written on 1 continues on 2. The runs and
// comparisons are tests/mpi_runs.h's; here are the scenes and the eulerian's rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/summary.h"
#include "tests/mpi_runs.h"

namespace parallax::eulerian {
namespace {

using mpi_testing::have_mpirun;
using mpi_testing::Rule;

// Runs the scene with `ranks` processes.
Summary run_with(int ranks, const std::string& scene, const std::string& args,
                 const std::string& tag) {
  const auto run = mpi_testing::run_on("eulerian", ranks, scene, args, scene + "-" + tag);
  EXPECT_EQ(run.status, 0) << "see " << run.log;
  return run.summary;
}

// Each metric within 1e-8 relative where both runs solve with the same sequence of operations up
// to the order of sums. An algebraic multigrid (`algebraic`: the cut-cell Poisson solve) builds
// another hierarchy on another partition, so its iteration counts differ and the metrics agree to
// the solves' tolerance only: within 1e-6 (measured 3e-8 relative on the cylinder).
void expect_same_metrics(const std::string& scene, const std::string& args, const std::string& tag,
                         bool algebraic = false) {
  const double relative = algebraic ? 1e-6 : 1e-8;
  const Summary one = run_with(1, scene, args, tag), two = run_with(2, scene, args, tag);
  mpi_testing::expect_same_metrics(
      one, two, relative, scene + ": ",
      [&](const std::string& name, double a, double b) {
        // Round-off of the volume of fluid (~1e-15), bounded on both rather than equal.
        if (name == "liquid_volume_error" || name == "volume_fraction_overshoot") {
          EXPECT_LE(std::max(a, b), 1e-12) << name;
          return true;
        }
        if (name != "divergence_max") return false;
        // The largest residual of the Poisson solves at their stopping point (~1e-11): another
        // decomposition sums in another order, so CG stops at another residual under the same
        // bound (the cylinder: 1.04715e-11 and 1.04739e-11). Bounded on both, and close.
        EXPECT_LE(std::max(a, b), 1e-10);
        if (!algebraic) {
          EXPECT_NEAR(a, b, std::max(1e-2 * std::max(a, b), 1e-15)) << scene;
        }
        return true;
      },
      [&](const std::string& name) { return algebraic && name.starts_with("poisson_iterations"); });
}

TEST(EulerianMpi, TwoRanksGiveTheMetricsOfOne) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed";
  expect_same_metrics("taylor-green-2d", "--level 1", "mg");
  expect_same_metrics("taylor-green-2d", "--level 1 --set solvers.eulerian.pressure_solver=fft",
                      "fft");
  expect_same_metrics("cavity-re100", "--level 0 --set time.end=2", "mg");
  expect_same_metrics("gerstner-window", "--level 1", "mg");
  expect_same_metrics("cylinder-dfg-2d1",
                      "--level 0 --set time.end=1 --set solvers.eulerian.cut_cells=false", "mg");
  expect_same_metrics("cylinder-dfg-2d1", "--level 0 --set time.end=1", "cut", true);
  // Two phases: the VOF's sweeps read two ghost layers across the ranks' edges; the variable-
  // density solve is BoomerAMG's, another hierarchy on another partition.
  expect_same_metrics("viscous-standing-wave", "--level 0 --set time.end=0.5", "vof", true);
}

// --- Restarts across rank counts ---------------------------------------------------------------

// The metrics held in solution units (mpi_testing::Rule) rather than relative: `divergence_max`
// (|div u| h / U, the largest residual of the Poisson solves, ~1e-11, so the solution's relative
// round-off 1e-16 is a relative change of 1e-16 / 1e-11 ~ 1e-5 of it) and the errors against the
// exact solution, `*_error*`, `*_deviation*` (kinetic_energy_decay_error_native is 8e-4: the decay
// rate's round-off 1e-15 is 1e-12 of it). The eulerian has no pressure rule.
Rule rule(const std::string& name) {
  if (name == "divergence_max" || name.find("_error") != std::string::npos ||
      name.find("_deviation") != std::string::npos)
    return Rule::solution_units;
  return Rule::relative;
}

// A checkpoint holds the distributed arrays by blocks of the global grid (core/checkpoint.h), so a
// run continues on another rank count. Each restarted run is compared with both uninterrupted runs
// (1 and 2 ranks): its first part summed in one order and its second in the other, it must be as
// close to either as 1e-12 (its rule); the uninterrupted runs are compared with each other too, for
// scale. Measured (largest differences, relative / in solution units):
//   taylor-green-2d, level 1 (periodic, Crank-Nicolson viscous step; 260 steps, stopped at 100):
//     2 ranks against 1, no restart  9.6e-15 (enstrophy)  2.7e-15 (a)
//     2 -> 1 against 1               2.2e-16              2.2e-16 (b)
//     2 -> 1 against 2               9.4e-15              2.8e-15
//     1 -> 2 against 1               9.8e-15              2.9e-15
//     1 -> 2 against 2               2.8e-16              2.2e-16
//   cavity-re100, level 0 to t = 1 (walls: the face arrays hold n + 1 faces across each wall; 256
//   steps, stopped at 100):
//     2 ranks against 1, no restart  2.7e-15 (kinetic_energy)  8.3e-18 (divergence_max)
//     2 -> 1 against 1               0 (bitwise)               8.3e-18
//     2 -> 1 against 2               2.7e-15                   0
//     1 -> 2 against 1               2.9e-15                   0
//     1 -> 2 against 2               1.5e-16                   8.3e-18
//   (a) kinetic_energy_decay_error_native: 3.3e-12 relative of its 8.0e-4, hence solution units.
//   (b) divergence_max: 2.6e-17, which is 2.6e-6 relative of its 1.0e-11.
// The restarted run takes the step count and end time of both.
void expect_restarts_across_ranks(const std::string& scene, const std::string& args,
                                  const std::string& tag, long stop) {
  const Summary one = run_with(1, scene, args, tag), two = run_with(2, scene, args, tag);
  mpi_testing::expect_restarts_across_ranks("eulerian", one, two, scene, args, tag, stop, rule,
                                            scene + ": ");
}

TEST(EulerianMpi, ACheckpointContinuesOnAnotherRankCount) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed";
  expect_restarts_across_ranks("taylor-green-2d", "--level 1", "restart", 100);
  expect_restarts_across_ranks("cavity-re100", "--level 0 --set time.end=1", "restart", 100);
}

}  // namespace
}  // namespace parallax::eulerian
