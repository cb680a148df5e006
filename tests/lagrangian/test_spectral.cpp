// The label solver's vorticity scheme (scheme spectral) on Gerstner's wave: ten periods at kA =
// 0.1, 0.3 and 0.6 (the scenes' checks: second order in dt, convergence in label spacing, phase
// speed, J and the Cauchy invariant at the solver tolerance, energy), the 100-period energy drift,
// the grid-scale monitor in the linear limit, the stop past the steepness it resolves, a restart,
// the scenes it refuses, and the rows its equations hold at.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analytic/gerstner.h"
#include "core/errors.h"
#include "core/run.h"
#include "lagrangian/lagrangian_solver.h"
#include "lagrangian/spectral_grid.h"
#include "tests/lagrangian/scene_runs.h"
#include "validation/reference_data.h"
#include "validation/run_metrics.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;
using testing::expect_checks_pass;
using testing::expect_restart_matches;
using testing::scratch;

// The Legendre rows are the Gauss–Legendre quadrature points: with their weights the cells
// integrate every polynomial in b of degree up to 2 nb - 1 exactly, and between the Lobatto nodes
// the rows see a nodal polynomial of degree nb (value and b-derivative) exactly. The Chebyshev
// rows' weights (pi / nb sqrt(1 - s^2)) integrate only approximately: the energy integral's error.
TEST(SpectralLabels, LegendreRowsAreGaussQuadraturePoints) {
  const double depth = 2.0, length = 1.0;
  for (int nb : {3, 8, 16}) {
    const SpectralGrid g(5, nb, 0.0, length, depth, RowPoints::legendre, true);
    for (int m = 0; m < nb; ++m) {
      EXPECT_GT(g.gauss_b(m), m ? g.gauss_b(m - 1) : -depth);
      EXPECT_LT(g.gauss_b(m), 0.0);
    }
    for (int d = 0; d < 2 * nb; ++d) {
      double sum = 0.0;
      for (int m = 0; m < nb; ++m)
        sum += g.weight(m) * g.na() * std::pow(1.0 + g.gauss_b(m) / depth, d);
      EXPECT_NEAR(sum, length * depth / (d + 1), 1e-13) << "nb " << nb << ", degree " << d;
    }
    Field f(g.rows(), g.na());
    for (int j = 0; j < g.rows(); ++j) f.row(j).setConstant(std::pow(1.0 + g.b(j) / depth, nb));
    const Field at = g.at_cells(f), db = g.db_cells(f);
    for (int m = 0; m < nb; ++m) {
      const double s = 1.0 + g.gauss_b(m) / depth;
      EXPECT_NEAR(at(m, 2), std::pow(s, nb), 1e-12);
      EXPECT_NEAR(db(m, 2), nb * std::pow(s, nb - 1) / depth, 1e-10);
    }
  }
  const SpectralGrid c(5, 8, 0.0, length, depth, RowPoints::chebyshev, true);
  double sum = 0.0;
  for (int m = 0; m < 8; ++m) sum += c.weight(m) * c.na() * std::pow(1.0 + c.gauss_b(m) / depth, 4);
  EXPECT_GT(std::abs(sum - length * depth / 5), 1e-6);
}

// Dealiased products along a keep the na Fourier modes of the exact product and drop the rest:
// on 9 nodes cos(3 k a)^2 = 1/2 + cos(6 k a)/2 is 1/2 (mode 6 lies beyond the grid's 4), where the
// nodal product folds mode 6 onto mode 3. times() is the same product as a matrix.
TEST(SpectralLabels, DealiasedProductsDropTheModesBeyondTheGrid) {
  const double k = 2.0 * std::numbers::pi;
  const SpectralGrid d(9, 2, 0.0, 1.0, 1.0, RowPoints::legendre, true);
  const SpectralGrid c(9, 2, 0.0, 1.0, 1.0, RowPoints::legendre, false);
  Field f(1, 9), v(1, 9);
  for (int i = 0; i < 9; ++i) f(0, i) = std::cos(3 * k * d.a(i)), v(0, i) = std::sin(k * d.a(i));
  const Field pd = d.product(f, f), pc = c.product(f, f);
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(pd(0, i), 0.5, 1e-14);
    EXPECT_NEAR(pc(0, i), 0.5 + 0.5 * std::cos(3 * k * d.a(i)), 1e-14);
  }
  const Eigen::VectorXd tv = d.times(f, Eigen::MatrixXd::Identity(9, 9)) * v.row(0).transpose();
  EXPECT_LT((tv - d.product(f, v).row(0).transpose()).norm(), 1e-14);
}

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

// kA = 0.6 is linearly unstable (0.16 1/s): a hundred periods hold the energy to 1e-6 only while
// the perturbation the step seeds stays small, at dt = T/12 800 (about 5.5 min on one core).
TEST(SpectralLabels, HundredPeriodsAtSixTenthsKeepTheEnergy) {
  expect_checks_pass("gerstner-deep-long-steep", {0});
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
  EXPECT_LT(m.at("jacobian_constraint_residual_max"), 1e-11);
  const Gerstner wave = Gerstner::from_scene(scene);
  const double scale = wave.cauchy_invariant(0.0);
  EXPECT_LT(m.at("cauchy_invariant_drift_max") * scale, 1e-13 * wave.omega());
}

// At kA = 0.9 Gerstner's wave is linearly unstable (16.2 1/s converged; lagrangian/README.md, CTest
// lagrangian.linear_stability): the perturbation grows from the scheme's seed until the highest
// Fourier mode holds grid-scale power, and the run stops unstable on that bound, with the
// position error still small, instead of carrying on.
TEST(SpectralLabels, GridScaleGrowthStopsTheRunUnstable) {
  const Scene scene =
      load_scene_file(case_file("gerstner-deep"), {"initial.gerstner.steepness=0.9"});
  const auto runs = run_levels(scene, "lagrangian", {0}, scratch("spectral-steep"));
  EXPECT_EQ(runs[0].summary.status, "unstable");
  EXPECT_NE(runs[0].summary.message.find("grid_scale_limit"), std::string::npos)
      << runs[0].summary.message;
  EXPECT_LT(runs[0].summary.metrics.at("position_error_max"), 0.01);
}

// With that bound lifted (to watch the instability grow), the map's grid-scale power passes 1e-4
// and the step's Newton iteration no longer converges (t = 0.7 s at level 0): that is the
// instability's end, and the run stops unstable, not failed (issue 25), saying so.
TEST(SpectralLabels, ANewtonFailureOnTheUnresolvedMapIsUnstable) {
  const Scene scene =
      load_scene_file(case_file("gerstner-deep"),
                      {"initial.gerstner.steepness=0.9", "solvers.lagrangian.grid_scale_limit=1"});
  const auto runs = run_levels(scene, "lagrangian", {0}, scratch("spectral-steep-lifted"));
  const std::string& m = runs[0].summary.message;
  EXPECT_EQ(runs[0].summary.status, "unstable") << m;
  EXPECT_NE(m.find("Newton iteration did not converge"), std::string::npos) << m;
  EXPECT_NE(m.find("the growth broke the step"), std::string::npos) << m;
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
