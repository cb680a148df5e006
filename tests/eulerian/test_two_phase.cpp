// The two-phase Eulerian stepper (eulerian/two_phase.h): water under air at rest stays at rest
// (the face densities and the variable-coefficient projection balance gravity column by column,
// with the surface inside a row of cells), holding the hydrostatic pressure; its volume is kept to
// round-off. A standing wave in a 3D box, uniform across z, follows the 2D one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/analytic/standing_wave.h"
#include "core/parallel.h"
#include "eulerian/settings.h"
#include "eulerian/two_phase.h"
#include "tests/eulerian/fixtures.h"

namespace parallax::eulerian {
namespace {

using testing::Box;

TEST(TwoPhase, WaterUnderAirStaysAtRest) {
  // The surface at y = 0.61, inside the row of cells between 0.6 and 0.625 (c = 0.4 there).
  const Scene scene = parse_scene(
      "name: tank\nfluid: {density: 1000.0, viscosity: 1.0e-3, above: {density: 1.2}}\n"
      "gravity: [0.0, -9.81]\n"
      "domain: {box: [[0, 0], [0.5, 1]], left: wall, right: wall, bottom: wall, top: wall}\n"
      "initial: {hydrostatic: {depth: 0.61}}\ntime: {end: 1.0}\n",
      "test", {}, solver_schemas());
  Box b(scene, {20, 40, 1});
  const Settings settings = Settings::from(default_options(option_schema()));
  TwoPhaseStepper stepper(b.scene, *b.layout, *b.bc, settings);
  stepper.initialise();
  const double v0 = stepper.vof().liquid_volume();
  EXPECT_NEAR(v0, 0.5 * 0.61, 1e-12);
  double t = 0.0;
  for (int n = 0; n < 50; ++n) {
    const double dt = stepper.stable_dt(0.5);
    ASSERT_GT(dt, 1e-4);
    stepper.advance(dt);
    t += dt;
  }
  // Against sqrt(g H) = 3.1 m/s, the speed a surface of this tank could reach.
  EXPECT_LT(stepper.max_velocity(), 1e-9) << "after t = " << t;
  EXPECT_LT(std::abs(stepper.vof().liquid_volume() - v0) / v0, 1e-14);
  // The pressure of the lowest cells: the weight of 0.61 - 0.0125 m of water and 0.39 of air
  // above them, up to the pressure's free constant (the closed box fixes its mean only): compare
  // the difference between the lowest and the highest cells.
  ReadArray p(stepper.pressure());
  const Strides at(b.layout->owned_cells());
  double bottom = 0.0, top = 0.0;
  for_each(b.layout->owned_cells(), [&](int i, int j, int k) {
    if (i != 0) return;
    if (j == 0) bottom = p[at.at(i, j, k)];
    if (j == 39) top = p[at.at(i, j, k)];
  });
  bottom = sum_all(bottom), top = sum_all(top);
  const double expected = 9.81 * (1000.0 * (0.61 - 0.0125) + 1.2 * (0.9875 - 0.61));
  EXPECT_NEAR(bottom - top, expected, 1e-6 * expected);
}

// The surface's cos(kx) mode over a0 after each of `steps` steps of dt.
std::vector<double> wave_history(const std::string& box, const std::string& sides,
                                 std::array<int, 3> cells, double dt, int steps) {
  const Scene scene = parse_scene(
      "name: wave\nfluid: {density: 1000.0, viscosity: 0.01, above: {density: 1.2, viscosity: "
      "0.01}}\ngravity: " +
          std::string(cells[2] > 1 ? "[0.0, -9.81, 0.0]" : "[0.0, -9.81]") +
          "\ndomain: {box: " + box +
          ", left: periodic, right: periodic, bottom: {wall: {slip: "
          "true}}, top: {wall: {slip: true}}" +
          sides +
          "}\ninitial: {standing_wave: {level: 0.0, amplitude: 0.02, wavelength: 1.0}}\n"
          "time: {end: 1.0}\n",
      "test", {}, solver_schemas());
  Box b(scene, cells);
  const Settings settings = Settings::from(default_options(option_schema()));
  TwoPhaseStepper stepper(b.scene, *b.layout, *b.bc, settings);
  stepper.initialise();
  std::vector<double> a;
  for (int n = 0; n < steps; ++n) {
    EXPECT_LE(dt, stepper.stable_dt(0.5));
    stepper.advance(dt);
    a.push_back(stepper.surface_mode(1.0) / 0.02);
  }
  return a;
}

TEST(TwoPhase, ThreeDimensionalWaveUniformInZFollowsTheTwoDimensionalOne) {
  // dt within both bounds (the 3D viscous one counts 1 / h_z^2 too). The VOF sweeps the same axes
  // in the same order (its z sweep moves nothing), the operators' z terms vanish: the histories
  // differ by the start's sampled fractions (bisected 6 times in 3D, 10 in 2D: about the
  // curvature k^2 a times (h / 64)^2, 4e-5 of a0) and the Poisson solves' tolerance - measured
  // 1.6e-6 of a0 - far below the scheme's own error against Prosperetti (0.12), checked there.
  const double dt = 0.008;
  const int steps = 100;
  const auto two = wave_history("[[0, -1], [1, 1]]", "", {16, 32, 1}, dt, steps);
  const auto three = wave_history("[[0, -1, 0], [1, 1, 0.125]]",
                                  ", back: periodic, front: periodic", {16, 32, 4}, dt, steps);
  const ViscousStandingWave exact(2.0 * std::numbers::pi, 0.01, 1000.0, 1.2, 9.81);
  double worst = 0.0, error = 0.0;
  for (int n = 0; n < steps; ++n) {
    worst = std::max(worst, std::abs(two[n] - three[n]));
    error = std::max(error, std::abs(two[n] - exact.amplitude((n + 1) * dt)));
  }
  std::printf("2D and 3D standing waves: largest difference %.2e of a0, the 2D error %.3f\n", worst,
              error);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(error, 0.01);
}

}  // namespace
}  // namespace parallax::eulerian
