// Two MPI ranks give the metrics of one: the parallax binary run under mpirun on the wave (a
// free-surface grid split in a and b) and the periodic vortex (split in both, ending at the
// distortion bound). A checkpoint written on 2 ranks continues on 1, and one written on 1 on 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/summary.h"
#include "tests/mpi_runs.h"

namespace parallax::lagrangian {
namespace {

using mpi_testing::have_mpirun;
using mpi_testing::Rule;

Summary run_with(int ranks, const std::string& scene, const std::string& args,
                 const std::string& tag = "") {
  return mpi_testing::run_on("lagrangian", ranks, scene, args, scene + tag).summary;
}

TEST(LagrangianMpi, TwoRanksGiveTheMetricsOfOne) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed";
  const Summary one = run_with(1, "gerstner-deep-period", "--level 0");
  const Summary two = run_with(2, "gerstner-deep-period", "--level 0");
  mpi_testing::expect_same_metrics(
      one, two, 1e-8, "", [](const std::string& name, double a, double b) {
        if (std::isnan(a)) {  // not computable (say, a gauge crossing once) on both
          EXPECT_TRUE(std::isnan(b)) << name;
          return true;
        }
        if (name == "jacobian_error_max") {  // the SHAKE residual: round-off, bounded on both
          EXPECT_LE(std::max(a, b), 1e-11);
          return true;
        }
        return false;
      });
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

// --- Restarts across rank counts ---------------------------------------------------------------

// Which metric takes which rule (mpi_testing::Rule) of the comparison of a restarted run with an
// uninterrupted one. Solution units: the errors against the exact solution, the drifts, the
// residuals and the shares of the kinetic energy. The pressure's metrics (in their units, the exact
// pressure's norm, rho g A: 1e-8): the pressure is the multiplier of the velocity projection
// (G W G^T p = ..., MUMPS LU), which amplifies round-off in a smooth mode growing with depth:
// wherever two runs are not bitwise equal, their nodes' positions and velocities agree to 4e-14 but
// their vertex pressures to 3e-9 only (the final checkpoints after one period of uninterrupted runs
// on 1 and 2 ranks: 1.5e-6 of the largest, 482; 2.2e-9 from 2 -> 1 ranks against 1), so the 1e-12
// does not hold for the pressure, restarted or not.
Rule rule(const std::string& name) {
  if (name == "pressure_error_l2_native" || name == "isobar_deviation_max") return Rule::pressure;
  // energy_drift is max |E - E0| / Ek0 with E ~ -4.9e3 and Ek0 = 5.3: one ulp of E is 1.7e-13
  // of it (E0 summed in one order and E(t) in another differ by that, 7.5e-7 relative). The
  // hourglass and alternation energies are shares of the kinetic energy.
  if (name.find("_error") != std::string::npos || name.find("_drift") != std::string::npos ||
      name.find("_deviation") != std::string::npos || name.ends_with("_energy_max"))
    return Rule::solution_units;
  return Rule::relative;
}

// The q2 scheme (the wave's default) keeps its nodes, vertex pressures and the monitors' initial
// Cauchy invariants by blocks of the global label grid (core/checkpoint.h), so a run continues on
// another rank count. Each restarted run is compared with both uninterrupted runs (1 and 2 ranks):
// its first part summed in one order and its second in the other, it must be as close to either
// as the rules above; the uninterrupted runs are compared with each other too, for scale. Measured
// (gerstner-deep-period, level 0, half a period: 400 steps, stopped at 150; largest differences,
// relative / in solution units / pressure):
//   2 ranks against 1, no restart  3.7e-15 (distortion_max)  1.7e-13 (energy_drift)  1.9e-10 (a)
//   2 -> 1 against 1               2.3e-15                   1.7e-13                 2.0e-10
//   2 -> 1 against 2               6.1e-15                   2.5e-14 (b)             1.2e-11
//   1 -> 2 against 1               2.1e-15                   2.4e-14 (b)             6.8e-11
//   1 -> 2 against 2               1.6e-15                   1.7e-13 (energy_drift)  1.2e-10
//   (a) isobar_deviation_max, the largest of the pressure's metrics each time.
//   (b) cauchy_invariant_drift_max.
// (pressure_error_l2_native: 8e-12 in its units, 1e-8 of its 8.2e-4.) The SHAKE iteration counts
// are equal, and so are the step counts and end times. The spectral scheme and SPH run on one rank
// only: a run or a restart of them under mpirun is refused at start.
TEST(LagrangianMpi, ACheckpointContinuesOnAnotherRankCount) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed";
  const std::string scene = "gerstner-deep-period", args = "--level 0 --set time.periods=0.5";
  const long stop = 150;
  const Summary one = run_with(1, scene, args, "-half"), two = run_with(2, scene, args, "-half");
  mpi_testing::expect_restarts_across_ranks("lagrangian", one, two, scene, args, "restart", stop,
                                            rule, "");
}

}  // namespace
}  // namespace parallax::lagrangian
