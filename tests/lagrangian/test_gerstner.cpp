// Gerstner's wave in labels: the scenes' checks (convergence in label spacing over one period,
// phase speed, J, energy), the spurious-mode monitor in the linear limit, and what the
// run loop does with a steepness at or past the cusp.
#include <gtest/gtest.h>

#include <vector>

#include "core/errors.h"
#include "core/run.h"
#include "tests/lagrangian/scene_runs.h"
#include "validation/reference_data.h"
#include "validation/run_metrics.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;
using testing::expect_checks_pass;
using testing::scratch;

TEST(Gerstner, SteepnessThreeTenthsConvergesAtSecondOrder) {
  expect_checks_pass("gerstner-deep-period", {0, 1, 2});
}

TEST(Gerstner, SteepnessOneTenthConvergesWithPhaseSpeedBelow1e4) {
  expect_checks_pass("gerstner-deep-period-ka01", {0, 1, 2});
}

// In the linear limit the wave is one Fourier mode in a. The node-to-node alternation (-1)^i of
// the node velocities starts at round-off (1e-33 of the kinetic energy) and picks up only the
// vertex/mid-node difference of the Q2 field during the period (measured 9.5e-11, 1.4e-11,
// 3.0e-12 of the kinetic energy on 8^2, 16^2, 32^2): content that converges away with the label
// spacing, not a free mode, which would sit at a level set by round-off or grow, whatever the
// spacing. J stays at the solver tolerance.
TEST(Gerstner, NodeAlternationConvergesAwayInTheLinearLimit) {
  const Scene scene =
      load_scene_file(case_file("gerstner-deep-period"), {"initial.gerstner.steepness=1e-4"});
  const auto runs = run_levels(scene, "lagrangian", {0, 1, 2}, scratch("alternation"));
  std::vector<double> energy;
  for (const auto& run : runs) {
    ASSERT_EQ(run.summary.status, "ok") << run.summary.message;
    const auto& m = run.summary.metrics;
    EXPECT_LT(m.at("jacobian_error_max"), 1e-11);
    energy.push_back(m.at("node_alternation_energy_max"));
  }
  // Halving the spacing divides it by at least 4 (second order in energy) at every refinement.
  EXPECT_LT(energy[1], energy[0] / 4) << energy[0] << " -> " << energy[1];
  EXPECT_LT(energy[2], energy[1] / 4) << energy[1] << " -> " << energy[2];
  EXPECT_LT(energy[0], 1e-9);
}

// The hourglass pattern proper, the element-to-element alternation (Bloch wavenumber pi/h, where
// a Q1 pairing's hourglass and checkerboard modes live): translation by one element leaves the
// discrete equations unchanged, so a linear wave never feeds it and it can only grow from
// round-off. Over ten periods at kA = 1e-4 it stays there: 5e-21 after the first steps, 4.8e-20
// after ten periods (a slow drift, not a growth; the same for constraint tolerances 1e-10 and
// 1e-14, so it is the pressure solve's round-off, not the SHAKE tolerance).
TEST(Gerstner, HourglassEnergyStaysAtRoundOffInTheLinearLimit) {
  const Scene scene = load_scene_file(case_file("gerstner-deep-period"),
                                      {"initial.gerstner.steepness=1e-4", "time.periods=10"});
  const auto runs = run_levels(scene, "lagrangian", {1}, scratch("hourglass"));
  ASSERT_EQ(runs[0].summary.status, "ok") << runs[0].summary.message;
  EXPECT_LT(runs[0].summary.metrics.at("hourglass_energy_max"), 1e-18);
}

// The monitor sees the mode when it is unstable: without the hourglass control, at kA = 0.3 the
// dynamic pressure's geometric stiffness drives it from round-off (3e-20) up by eleven orders of
// magnitude until the grid tangles at t = 0.63 s; with the control the same wave's nonlinear
// grid-scale content rises to ~1e-8 within a quarter period and stays bounded.
TEST(Gerstner, HourglassEnergyGrowsWithoutTheHourglassControl) {
  auto growth = [](const std::string& stiffness, const std::string& name) {
    const Scene scene = load_scene_file(case_file("gerstner-deep-period"),
                                        {"solvers.lagrangian.hourglass_stiffness=" + stiffness});
    const auto runs = run_levels(scene, "lagrangian", {1}, scratch(name));
    const Table log = read_table(runs[0].dir / "monitor.csv");
    const auto t = log.column("t"), e = log.column("hourglass_energy");
    // The largest value over each half of the run.
    double first = 0.0, second = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      double& half = t[i] < 0.5 * t.back() ? first : second;
      half = std::max(half, e[i]);
    }
    return std::pair{runs[0].summary.status, second / first};
  };
  const auto [free_status, free_growth] = growth("0", "hourglass-free");
  EXPECT_EQ(free_status, "unstable");
  EXPECT_GT(free_growth, 100.0);
  const auto [held_status, held_growth] = growth("5", "hourglass-held");
  EXPECT_EQ(held_status, "ok");
  EXPECT_LT(held_growth, 10.0);
}

TEST(Gerstner, SteepnessAtTheCuspIsRefused) {
  try {
    load_scene_file(case_file("gerstner-deep-period"), {"initial.gerstner.steepness=1.0"});
    FAIL() << "kA = 1 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cusp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace parallax::lagrangian
