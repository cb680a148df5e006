// The Taylor–Green vortex in labels (labels = initial positions, periodic in a and b, viscous by
// Gerber's term). At the hyperbolic points the flow strains the label grid exponentially: dX/da =
// diag(e^s, e^-s) with s(t) = k U int_0^t F = k U (1 - e^{-2 nu k^2 t}) / (2 nu k^2), so
// cond(dX/da) = e^{2 s} reaches the distortion bound B at s = ln(B) / 2. The solver must follow the
// exact vortex until then and stop there, unstable, saying why.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analytic/taylor_green.h"
#include "core/errors.h"
#include "core/run.h"
#include "tests/lagrangian/scene_runs.h"
#include "validation/run_metrics.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;
using testing::scratch;

double exact_distortion_time(const Scene& scene, double bound) {
  const TaylorGreen tg = TaylorGreen::from_scene(scene);
  const double k = tg.wavenumber(), u = std::get<TaylorGreenState>(scene.initial).velocity;
  const double r = 2.0 * *scene.fluid.viscosity * k * k, s = 0.5 * std::log(bound);
  return -std::log(1.0 - r * s / (k * u)) / r;
}

struct Outcome {
  std::string message;
  Metrics metrics;
};

// Drives the solver as the run loop does, up to the end or the first SolverUnstable.
Outcome drive(const Scene& scene, int level) {
  auto solver = make_solver("lagrangian");
  solver->start(scene, scene.level("lagrangian", level));
  Outcome o;
  try {
    while (solver->time() < scene.time.end) solver->advance(solver->stable_dt());
  } catch (const SolverUnstable& e) {
    o.message = e.what();
  }
  o.metrics = solver->metrics();
  return o;
}

TEST(TaylorGreen, FollowsTheVortexUntilTheDistortionBound) {
  const Scene scene = load_scene_file(case_file("taylor-green-2d"));
  const double t_exact = exact_distortion_time(scene, 50.0);
  EXPECT_NEAR(t_exact, 0.3573, 1e-4);
  const Outcome coarse = drive(scene, 0), fine = drive(scene, 1);
  for (const auto* o : {&coarse, &fine}) {
    EXPECT_NE(o->message.find("distortion_limit"), std::string::npos) << o->message;
    ASSERT_TRUE(o->metrics.count("distortion_time"));
    EXPECT_NEAR(o->metrics.at("distortion_time") / t_exact, 1.0, 0.02);
  }
  std::printf(
      "  distortion time %.4f s (16^2), %.4f s (32^2), exact %.4f s; velocity error %.3g, %.3g\n",
      coarse.metrics.at("distortion_time"), fine.metrics.at("distortion_time"), t_exact,
      coarse.metrics.at("velocity_error_l2_native"), fine.metrics.at("velocity_error_l2_native"));
  // The label velocity against the exact vortex at the positions, just before the bound.
  EXPECT_LT(fine.metrics.at("velocity_error_l2_native"), 0.01);
  EXPECT_GT(
      coarse.metrics.at("velocity_error_l2_native") / fine.metrics.at("velocity_error_l2_native"),
      3.0);
  EXPECT_LT(fine.metrics.at("jacobian_error_max"), 1e-11);
}

TEST(TaylorGreen, TheRunEndsUnstableAtTheBound) {
  const Scene scene = load_scene_file(case_file("taylor-green-2d"));
  auto solver = make_solver("lagrangian");
  RunOptions options;
  options.out_dir = scratch("taylor-green-run");
  options.progress = options.header = options.write_fields = false;
  options.run_metrics = run_metrics;
  const RunResult r = run(scene, *solver, options);
  EXPECT_EQ(r.summary.status, "unstable");
  EXPECT_NE(r.summary.message.find("distortion_limit"), std::string::npos) << r.summary.message;
  EXPECT_NEAR(r.summary.time, exact_distortion_time(scene, 50.0), 0.02);
}

}  // namespace
}  // namespace parallax::lagrangian
