// The eulerian solver inside the run loop: restarts equal uninterrupted runs, a failing Poisson
// solve stops the run with PETSc's reason, a forced step above the bound is refused, only the
// scene's terms are built, the scene's PETSc options reach the solver, 3D runs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/run.h"
#include "tests/eulerian/scene_runs.h"
#include "validation/run_metrics.h"

namespace parallax::eulerian {
namespace {

using testing::case_file;
using testing::scratch;

RunOptions quiet(const std::filesystem::path& dir) {
  RunOptions o;
  o.out_dir = dir;
  o.progress = o.header = false;
  o.write_fields = true;
  o.run_metrics = run_metrics;
  return o;
}

void expect_restart_equals_straight_run(const std::string& name,
                                        const std::vector<std::string>& overrides, int level,
                                        long stop_after) {
  const Scene scene = load_scene_file(case_file(name), overrides);
  const auto root = scratch("restart") / name;
  std::filesystem::remove_all(root);
  RunOptions straight = quiet(root / "straight");
  straight.level = level;
  auto a = make_solver("eulerian");
  const RunResult full = run(scene, *a, straight);
  ASSERT_EQ(full.summary.status, "ok") << full.summary.message;

  RunOptions first = quiet(root / "interrupted");
  first.level = level;
  first.stop_after_steps = stop_after;
  auto b = make_solver("eulerian");
  const RunResult part = run(scene, *b, first);
  ASSERT_EQ(part.summary.status, "stopped");
  EXPECT_EQ(part.summary.steps, stop_after);
  RunOptions second = first;
  second.stop_after_steps.reset();
  second.restart = true;
  auto c = make_solver("eulerian");
  const RunResult rest = run(scene, *c, second);
  ASSERT_EQ(rest.summary.status, "ok") << rest.summary.message;
  EXPECT_EQ(rest.summary.steps, full.summary.steps);
  for (const auto& [k, v] : full.summary.metrics) {
    if (k.ends_with("_per_second")) continue;
    EXPECT_NEAR(rest.summary.metrics.at(k), v, 1e-12 * std::abs(v) + 1e-300) << name << ": " << k;
  }
}

TEST(EulerianRun, RestartEqualsAnUninterruptedRun) {
  expect_restart_equals_straight_run("taylor-green-2d", {}, 0, 57);
  expect_restart_equals_straight_run("cavity-re100", {"time.end=1"}, 0, 101);
  expect_restart_equals_straight_run("gerstner-window", {}, 0, 20);
  // Forces: the momentum-balance history and the force series come back from the checkpoint.
  expect_restart_equals_straight_run("cylinder-dfg-2d2",
                                     {"time.end=0.3", "monitor.statistics_from=0.1"}, 0, 150);
}

TEST(EulerianRun, FailingPoissonSolveStopsWithPetscsReason) {
  const Scene scene = load_scene_file(case_file("cavity-re100"),
                                      {"time.end=0.1", "solvers.eulerian.petsc=-ksp_max_it 2",
                                       "solvers.eulerian.divergence_tolerance=1e-16"});
  auto solver = make_solver("eulerian");
  const RunResult r = run(scene, *solver, quiet(scratch("failure")));
  EXPECT_EQ(r.summary.status, "failed");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.summary.message.find("DIVERGED_ITS"), std::string::npos) << r.summary.message;
  EXPECT_NE(r.summary.message.find("pressure Poisson"), std::string::npos) << r.summary.message;
}

TEST(EulerianRun, StepAboveTheBoundIsRefused) {
  const Scene scene = load_scene_file(case_file("cavity-re100"), {"time.dt=0.1"});
  auto solver = make_solver("eulerian");
  try {
    run(scene, *solver, quiet(scratch("refused")));
    FAIL() << "a step 50 times the CFL bound was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("advective CFL"), std::string::npos) << e.what();
  }
}

bool has_term(const std::vector<Term>& terms, const std::string& name) {
  for (const auto& t : terms) {
    if (t.name == name) return true;
  }
  return false;
}

const Term* find_term(const std::vector<Term>& terms, const std::string& name) {
  for (const auto& t : terms) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

// terms() asks the components the solver built (solver.cpp, built_terms): a term the scene does
// not have has no component, hence no line.
TEST(EulerianRun, BuildsOnlyTheScenesTerms) {
  auto solver = make_solver("eulerian");
  const Scene tg = load_scene_file(case_file("taylor-green-2d"));
  EXPECT_TRUE(has_term(solver->terms(tg), "viscous diffusion"));
  // The detail is the built operator's own account of itself (eulerian/viscous.cpp).
  EXPECT_NE(find_term(solver->terms(tg), "viscous diffusion")->detail.find("CG + Jacobi"),
            std::string::npos);
  EXPECT_FALSE(has_term(solver->terms(tg), "immersed bodies"));
  EXPECT_FALSE(has_term(solver->terms(tg), "gravity"));
  EXPECT_FALSE(has_term(solver->terms(tg), "body force"));
  const Scene wave = load_scene_file(case_file("gerstner-window"));
  EXPECT_FALSE(has_term(solver->terms(wave), "viscous diffusion"));
  EXPECT_TRUE(has_term(solver->terms(wave), "gravity"));
  const Scene channel = load_scene_file(case_file("poiseuille-2d"));
  EXPECT_TRUE(has_term(solver->terms(channel), "body force"));
  EXPECT_TRUE(has_term(solver->terms(channel), "viscous diffusion"));
  // A free surface: the two-phase terms, gravity, and no viscous stress (inviscid water, air by
  // default inviscid then) nor surface tension (the scene gives none); with sigma, it is built.
  const Scene tank = load_scene_file(case_file("hydrostatic-tank"),
                                     {"solvers.eulerian.levels=[{cells: [20, 24]}]"});
  EXPECT_TRUE(solver->supports(tank).ok);
  EXPECT_TRUE(has_term(solver->terms(tank), "volume of fluid"));
  EXPECT_TRUE(has_term(solver->terms(tank), "gravity"));
  EXPECT_FALSE(has_term(solver->terms(tank), "viscous stress"));
  EXPECT_FALSE(has_term(solver->terms(tank), "surface tension"));
  const Scene drop = load_scene_file(case_file("static-drop"));
  EXPECT_TRUE(has_term(solver->terms(drop), "surface tension"));
  EXPECT_TRUE(has_term(solver->terms(drop), "viscous stress"));
  EXPECT_FALSE(has_term(solver->terms(drop), "gravity"));
  const Support fft = solver->supports(
      load_scene_file(case_file("cavity-re100"), {"solvers.eulerian.pressure_solver=fft"}));
  EXPECT_FALSE(fft.ok);
}

// What info prints is what runs: the pressure solver named is the one built for the option, the
// PETSc options or the cut cells, and the terms of an unstarted solver (info) equal those of one
// started on the scene's first level (the run header).
TEST(EulerianRun, TermsDescribeTheBuiltPressureSolver) {
  const auto projection = [](const Scene& scene) {
    const auto terms = make_solver("eulerian")->terms(scene);
    const Term* t = find_term(terms, "pressure projection");
    return t ? t->detail : std::string("(no projection)");
  };
  const std::string tg = case_file("taylor-green-2d");
  const std::string multigrid =
      projection(load_scene_file(tg, {"solvers.eulerian.pressure_solver=multigrid"}));
  EXPECT_NE(multigrid.find("CG + matrix-free multigrid V(1,1)"), std::string::npos) << multigrid;
  EXPECT_EQ(multigrid.find("BoomerAMG"), std::string::npos) << multigrid;
  EXPECT_EQ(projection(load_scene_file(tg)), multigrid);  // auto is multigrid without cut cells
  const std::string amg =
      projection(load_scene_file(tg, {"solvers.eulerian.pressure_solver=boomeramg"}));
  EXPECT_NE(amg.find("CG + hypre BoomerAMG"), std::string::npos) << amg;
  const std::string pcmg =
      projection(load_scene_file(tg, {"solvers.eulerian.pressure_solver=pcmg"}));
  EXPECT_NE(pcmg.find("CG + PETSc PCMG"), std::string::npos) << pcmg;
  EXPECT_NE(projection(load_scene_file(tg, {"solvers.eulerian.pressure_solver=fft"})).find("FFTW"),
            std::string::npos);
  // PETSc options that replace the preconditioner show in what is printed.
  const std::string replaced =
      projection(load_scene_file(tg, {"solvers.eulerian.petsc=-pc_type jacobi"}));
  EXPECT_NE(replaced.find("cg + jacobi (from PETSc options)"), std::string::npos) << replaced;

  // Cut cells: BoomerAMG on their operator, said so; an explicit multigrid is refused, not
  // silently replaced.
  const std::string dfg = case_file("cylinder-dfg-2d1");
  const std::string cut = projection(load_scene_file(dfg));
  EXPECT_NE(cut.find("CG + hypre BoomerAMG on the cut-cell operator"), std::string::npos) << cut;
  const Support refused =
      make_solver("eulerian")
          ->supports(load_scene_file(dfg, {"solvers.eulerian.pressure_solver=multigrid"}));
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.reason.find("boomeramg"), std::string::npos) << refused.reason;

  for (const auto& [file, overrides] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {tg, {"solvers.eulerian.pressure_solver=multigrid"}}, {dfg, {}}}) {
    const Scene scene = load_scene_file(file, overrides);
    const auto printed = make_solver("eulerian")->terms(scene);
    auto started = make_solver("eulerian");
    started->start(scene, scene.level("eulerian", 0));
    const auto built = started->terms(scene);
    ASSERT_EQ(printed.size(), built.size()) << file;
    for (std::size_t i = 0; i < built.size(); ++i) {
      EXPECT_EQ(printed[i].name, built[i].name);
      EXPECT_EQ(printed[i].detail, built[i].detail);
    }
  }
}

// The scene's PETSc options reach the pressure solve: BoomerAMG takes other iteration counts and
// gives the same flow.
TEST(EulerianRun, ScenePetscOptionsReachThePressureSolve) {
  const auto mg = testing::expect_checks_pass("taylor-green-2d", {1});
  const auto amg = testing::expect_checks_pass("taylor-green-2d", {1},
                                               {"solvers.eulerian.petsc=-pc_type hypre"});
  const auto& a = mg[0].summary.metrics;
  const auto& b = amg[0].summary.metrics;
  EXPECT_NE(a.at("poisson_iterations_mean"), b.at("poisson_iterations_mean"));
  EXPECT_NEAR(a.at("velocity_error_l2"), b.at("velocity_error_l2"),
              1e-8 * a.at("velocity_error_l2"));
}

// The same 2D vortex in a 3D box (uniform along z): the 3D code paths against the exact flow.
TEST(EulerianRun, TaylorGreenInThreeDimensions) {
  const std::string text = R"(name: taylor-green-3d-slab
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0, 0, 0], [1, 1, 0.5]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
  back: wall
  front: {wall: {slip: true}}
initial: {taylor_green: {velocity: 1.0}}
time: {end: 0.25, cfl: 0.5}
solvers:
  eulerian:
    levels: [{cells: [16, 16, 8]}, {cells: [32, 32, 16]}]
)";
  std::vector<double> errors;
  for (int level : {0, 1}) {
    const Scene scene = parse_scene(
        text, "tg3d", {"domain.back=" + std::string("{wall: {slip: true}}")}, solver_schemas());
    auto solver = make_solver("eulerian");
    RunOptions o = quiet(scratch("tg3d") / std::to_string(level));
    o.level = level;
    const RunResult r = run(scene, *solver, o);
    ASSERT_EQ(r.summary.status, "ok") << r.summary.message;
    errors.push_back(r.summary.metrics.at("velocity_error_l2_native"));
    EXPECT_LT(r.summary.metrics.at("divergence_max"), 1e-10);
  }
  EXPECT_GT(std::log2(errors[0] / errors[1]), 1.9) << errors[0] << " " << errors[1];
}

// A parabolic inflow through a channel to an outflow (p = 0, du/dn = 0) settles to plane
// Poiseuille flow: the profile is carried to the outflow, where the flux leaves.
TEST(EulerianRun, ChannelFromParabolicInflowToOutflow) {
  const std::string text = R"(name: channel
fluid: {density: 1.0, viscosity: 0.05}
domain:
  box: [[0, 0], [4, 1]]
  left: {inflow: {profile: parabolic, velocity: 1.0}}
  right: outflow
  bottom: wall
  top: wall
time: {end: 12.0, cfl: 0.5}
solvers:
  eulerian:
    levels: [{cells: [64, 16]}]
)";
  const Scene scene = parse_scene(text, "channel", {}, solver_schemas());
  auto solver = make_solver("eulerian");
  const RunResult r = run(scene, *solver, quiet(scratch("channel")));
  ASSERT_EQ(r.summary.status, "ok") << r.summary.message;
  EXPECT_LT(r.summary.metrics.at("divergence_max"), 1e-10);
  std::vector<Vec> points;
  for (double x : {1.0, 3.0, 4.0}) {
    for (int j = 0; j <= 20; ++j) points.emplace_back(x, j / 20.0, 0.0);
  }
  std::vector<Vec> u(points.size());
  solver->sample_velocity(points, u);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double y = points[p][1];
    EXPECT_NEAR(u[p][0], 4.0 * y * (1.0 - y), 0.01) << "at x = " << points[p][0] << ", y = " << y;
    EXPECT_NEAR(u[p][1], 0.0, 0.01) << "at x = " << points[p][0] << ", y = " << y;
  }
}

}  // namespace
}  // namespace parallax::eulerian
