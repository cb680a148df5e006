// Adami's wall dummies and the free surface in a tank at rest: the dummies' extrapolated
// pressure continues rho0 g (H - y) below the floor, the fluid fraction falls through 1/2 at the
// surface, and particles that leave the box are counted, more than 1 % stopping the run.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "rig.h"
#include "sph/diagnostics.h"

namespace parallax::sph::test {
namespace {

const std::string tank =
    "name: tank\nfluid: {density: 1000.0}\ngravity: [0.0, -9.81]\n"
    "domain: {box: [[0, 0], [1, 1.2]], left: wall, right: wall, bottom: wall, top: free_surface}\n"
    "initial: {hydrostatic: {depth: 1.0}}\ntime: {end: 1.0}\n"
    "solvers: {sph: {levels: [{spacing: 0.025}]}}\n";

TEST(SphWalls, DummiesTakeTheHydrostaticPressure) {
  Rig r = make_rig(tank);
  System& s = *r.system;
  ASSERT_EQ(wall_layers(s.settings), 3);
  s.fluid.u_sweep = s.fluid.u;
  r.dynamics->walls(s);
  long checked = 0;
  for (long w = 0; w < s.walls.size(); ++w) {
    const double x = s.walls.x[0][w], y = s.walls.x[1][w];
    if (y > 0.0 || x < 0.1 || x > 0.9 || y < -2 * s.settings.dx) continue;
    const double exact = 1000.0 * 9.81 * (1.0 - y);
    EXPECT_NEAR(s.walls.p[w], exact, 0.01 * exact) << "dummy at " << x << ", " << y;
    EXPECT_NEAR(s.walls.u_viscous[0][w], 0.0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(SphWalls, FreeSurfaceWhereTheFluidFractionIsOneHalf) {
  Rig r = make_rig(tank);
  System& s = *r.system;
  s.equation_of_state();
  for (double x : {0.2, 0.5, 0.77}) {
    const auto eta = surface_elevation(s, r.dynamics->interactions(), x);
    ASSERT_TRUE(eta.has_value());
    EXPECT_NEAR(*eta, 1.0, 0.1 * s.settings.dx) << x;
  }
  r.dynamics->interactions().concentration(s);
  const long surface = free_surface_particles(s);
  EXPECT_GE(surface, 40);  // the top row (40 particles) and no more than two rows
  EXPECT_LE(surface, 80);
}

TEST(SphWalls, ParticlesLeavingAreCountedAndMoreThanOnePercentStopsTheRun) {
  Rig r = make_rig(tank);
  System& s = *r.system;
  const long n = s.fluid.size();
  for (long i = 0; i < n / 200; ++i) s.fluid.x[0][i] = 10.0;  // 0.5 % beyond the right wall
  s.after_drift();
  EXPECT_EQ(s.lost, n / 200);
  EXPECT_EQ(s.fluid.size(), n - n / 200);
  EXPECT_EQ(s.lost_beyond[1], n / 200);
  EXPECT_EQ(s.splashed_out, 0);                               // through the wall, not over it
  for (long i = 0; i < n / 100; ++i) s.fluid.x[1][i] = -5.0;  // through the floor
  try {
    s.after_drift();
    ADD_FAILURE() << "more than 1 % lost and no stop";
  } catch (const SolverUnstable& e) {
    // The message says where they went.
    EXPECT_NE(std::string(e.what()).find(fmt::format("{} beyond y <", n / 100)), std::string::npos)
        << e.what();
  }
}

TEST(SphWalls, ASplashAboveTheOpenTopIsKeptAndItsNeighboursFound) {
  Rig r = make_rig(tank);
  System& s = *r.system;
  const long n = s.fluid.size();
  // Two particles in flight far above the top (the grid ends 0.6 m above it), 0.02 m apart.
  for (long i : {0L, 1L}) s.fluid.x[0][i] = 0.5, s.fluid.x[1][i] = 20.0 + 0.02 * i;
  s.after_drift();
  s.sort_fluid();
  EXPECT_EQ(s.lost, 0);
  ASSERT_EQ(s.fluid.size(), n);
  long high = -1;
  for (long i = 0; i < n; ++i) {
    if (s.fluid.x[1][i] > 19.0) high = i;
  }
  ASSERT_GE(high, 0);
  // The neighbour search clamps both into the grid's top row and still pairs them: div r of an
  // isolated particle is 0, of one with a neighbour positive.
  s.equation_of_state();  // the volumes m / rho
  r.dynamics->interactions().concentration(s);
  EXPECT_GT(s.fluid.div_r[high], 0.0);
  // Beyond the side walls it is lost, above the top or not.
  s.fluid.x[0][high] = 1.5;
  s.after_drift();
  EXPECT_EQ(s.lost, 1);
  EXPECT_EQ(s.lost_beyond[1], 1);  // beyond x+
  EXPECT_EQ(s.splashed_out, 1);    // over the top of the right wall
}

TEST(SphWalls, BeyondAnOpenSideGravityDoesNotPullBackAParticleIsLost) {
  Rig r = make_rig(tank);
  const ParticleRegion pulled = particle_region(r.scene, r.settings);
  EXPECT_EQ(pulled.keep_hi[1], INFINITY);       // the open top, gravity along -y
  EXPECT_EQ(pulled.keep_lo[1], pulled.lo[1]);   // the floor's wall layers
  EXPECT_EQ(pulled.keep_hi[0], pulled.hi[0]);   // the side walls
  EXPECT_NEAR(pulled.hi[1], 1.2 + 0.6, 1e-12);  // the grid: half the box above the top
  Settings weightless = r.settings;
  weightless.acceleration = Vec::Zero();
  const ParticleRegion free = particle_region(r.scene, weightless);
  EXPECT_EQ(free.keep_hi[1], free.hi[1]);
  System& s = *r.system;
  s.set_escape_bounds(free.keep_lo, free.keep_hi, free.box_lo, free.box_hi);
  s.fluid.x[1][0] = 20.0;
  s.after_drift();
  EXPECT_EQ(s.lost, 1);
}

}  // namespace
}  // namespace parallax::sph::test
