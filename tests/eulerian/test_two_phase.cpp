// The two-phase Eulerian stepper (eulerian/two_phase.h): water under air at rest stays at rest
// (the face densities and the variable-coefficient projection balance gravity column by column,
// with the surface inside a row of cells), holding the hydrostatic pressure; its volume is kept to
// round-off.
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace parallax::eulerian
