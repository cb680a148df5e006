// The label solver's vorticity scheme (scheme spectral) on Gerstner's wave: ten periods at kA =
// 0.1, 0.3 and 0.6 (the scenes' checks: second order in dt, convergence in label spacing, phase
// speed, J and the Cauchy invariant at the solver tolerance, energy), the 100-period energy drift,
// the grid-scale monitor in the linear limit, the stop past the steepness it resolves, a restart,
// and the scenes it refuses.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analytic/gerstner.h"
#include "core/errors.h"
#include "core/run.h"
#include "lagrangian/lagrangian_solver.h"
#include "tests/lagrangian/scene_runs.h"
#include "validation/reference_data.h"
#include "validation/run_metrics.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;
using testing::expect_checks_pass;
using testing::expect_restart_matches;
using testing::scratch;

TEST(SpectralLabels, TenPeriodsAtThreeTenthsConvergeAtSecondOrderInTime) {
  expect_checks_pass("gerstner-deep", {0, 1, 2});
}

TEST(SpectralLabels, TenPeriodsConvergeInLabelSpacing) {
  expect_checks_pass("gerstner-deep-labels", {0, 1, 2});
}

TEST(SpectralLabels, TenPeriodsAtOneTenth) {
  expect_checks_pass("gerstner-deep", {0, 1}, {"initial.gerstner.steepness=0.1"});
}

TEST(SpectralLabels, TenPeriodsAtSixTenths) {
  expect_checks_pass("gerstner-deep", {0, 1}, {"initial.gerstner.steepness=0.6"});
}

TEST(SpectralLabels, HundredPeriodsKeepTheEnergy) {
  expect_checks_pass("gerstner-deep-long", {0});
}

// In the linear limit the wave is the first Fourier mode in a. Over ten periods the highest mode
// holds only what the Newton tolerance leaves (J to 1e-12 absolute, against the wave's gradients
// of 1e-4: about 1e-19 of the power) and does not grow; J stays at the tolerance, and the Cauchy
// invariant at round-off (its absolute error against omega, as the invariant itself is
// 2 omega (kA)^2 = 1.6e-7 1/s here).
TEST(SpectralLabels, GridScaleContentStaysAtTheToleranceInTheLinearLimit) {
  const Scene scene =
      load_scene_file(case_file("gerstner-deep"), {"initial.gerstner.steepness=1e-4"});
  const auto runs = run_levels(scene, "lagrangian", {0}, scratch("spectral-linear"));
  ASSERT_EQ(runs[0].summary.status, "ok") << runs[0].summary.message;
  const auto& m = runs[0].summary.metrics;
  EXPECT_LT(m.at("nyquist_energy_max"), 1e-16);
  const Table log = read_table(runs[0].dir / "monitor.csv");
  const auto t = log.column("t"), e = log.column("nyquist_energy");
  double first = 0.0, second = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    double& half = t[i] < 0.5 * t.back() ? first : second;
    half = std::max(half, e[i]);
  }
  EXPECT_LT(second, 10.0 * first) << first << " -> " << second;
  EXPECT_LT(m.at("jacobian_error_max"), 1e-11);
  const Gerstner wave = Gerstner::from_scene(scene);
  const double scale = wave.cauchy_invariant(0.0);
  EXPECT_LT(m.at("cauchy_invariant_drift_max") * scale, 1e-13 * wave.omega());
}

// Past the steepness the grid resolves, the highest Fourier mode grows from round-off (at kA =
// 0.9 on 17 x 16 labels, about tenfold every 0.04 s from t = 0.3 s): the run stops unstable on the
// grid-scale bound, with the position error still small, instead of carrying on.
TEST(SpectralLabels, GridScaleGrowthStopsTheRunUnstable) {
  const Scene scene =
      load_scene_file(case_file("gerstner-deep"), {"initial.gerstner.steepness=0.9"});
  const auto runs = run_levels(scene, "lagrangian", {0}, scratch("spectral-steep"));
  EXPECT_EQ(runs[0].summary.status, "unstable");
  EXPECT_NE(runs[0].summary.message.find("grid_scale_limit"), std::string::npos)
      << runs[0].summary.message;
  EXPECT_LT(runs[0].summary.metrics.at("position_error_max"), 0.01);
}

// A restart reads the positions, the last step's velocity and accelerations, and the monitors'
// references, and then refactors its Newton Jacobian: the run ends with the uninterrupted run's
// metrics to the Newton tolerance (positions to ~1e-13 m; the pressure, from second differences,
// to ~1e-11 of its scale), and the iteration counts differ, as the Jacobian's age does.
TEST(SpectralLabels, ARestartedRunEqualsAnUninterruptedOne) {
  const Scene scene = load_scene_file(case_file("gerstner-deep"), {"time.periods=1"});
  expect_restart_matches(scene, "spectral", 150, 1e-9,
                         {"newton_iterations_mean", "jacobian_factorizations"});
}

TEST(SpectralLabels, RefusesAViscousScene) {
  const Scene scene =
      load_scene_file(case_file("taylor-green-2d"), {"solvers.lagrangian.scheme=spectral"});
  const auto solver = make_solver();
  const Support s = solver->supports(scene);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("scheme q2"), std::string::npos) << s.reason;
  EXPECT_THROW(solver->start(scene, scene.level("lagrangian", 0)), InputError);
}

}  // namespace
}  // namespace parallax::lagrangian
