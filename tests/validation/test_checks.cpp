// The judging layer: every verdict can go either way. A missing run, a run that ended otherwise
// than the scene expects, an absent or NaN metric fail; checks outside the run plan are not run;
// cross checks compare two solvers' values or their sampled velocity fields.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "validation/checks.h"
#include "validation/registry.h"

namespace parallax {
namespace {

// A Taylor–Green scene (every solver knows it) with the given checks appended.
Scene scene_with(const std::string& checks) {
  const std::string text = R"(name: judged
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
initial:
  taylor_green: {velocity: 1.0}
time: {end: 0.1, cfl: 0.5}
output: {interval: 0.05}
solvers:
  eulerian:
    levels: [{cells: [8, 8]}, {cells: [16, 16]}]
  sph:
    levels: [{cells: [8, 8]}]
  lagrangian:
    levels: [{cells: [8, 8]}]
    expect: unstable
checks:
)" + checks;
  return parse_scene(text, "judged.yaml", {}, solver_schemas());
}

LevelRun run_of(const std::string& solver, int level, Metrics metrics,
                const std::string& status = "ok") {
  LevelRun r;
  r.level = level;
  r.summary.solver = solver;
  r.summary.level = level;
  r.summary.status = status;
  r.summary.metrics = std::move(metrics);
  r.summary.resolution.h = 1.0 / (8 << level);
  return r;
}

CheckOutcome only(const std::vector<CheckOutcome>& outcomes) {
  EXPECT_EQ(outcomes.size(), 1u);
  return outcomes.empty() ? CheckOutcome{} : outcomes.front();
}

const char* bound_check = R"(  - {metric: velocity_error_l2, solver: eulerian, below: 1.0e-2}
)";

TEST(Checks, AMetricInBoundsPasses) {
  const Scene s = scene_with(bound_check);
  const auto o =
      only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", 5e-3}})}}},
                        {{"eulerian", {0}}}));
  EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::pass) << o.detail;
  EXPECT_DOUBLE_EQ(o.value, 5e-3);
}

TEST(Checks, AMetricOutOfBoundsFails) {
  const Scene s = scene_with(bound_check);
  const auto o =
      only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", 2e-2}})}}},
                        {{"eulerian", {0}}}));
  EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::fail);
}

TEST(Checks, AMissingMetricFails) {
  const Scene s = scene_with(bound_check);
  const auto o = only(judge_checks(
      s, {{"eulerian", {run_of("eulerian", 0, {{"divergence_max", 0}})}}}, {{"eulerian", {0}}}));
  EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::fail);
  EXPECT_NE(o.detail.find("reports no velocity_error_l2"), std::string::npos) << o.detail;
}

TEST(Checks, ANaNOrInfiniteMetricFails) {
  const Scene s = scene_with(bound_check);
  for (double bad : {NAN, INFINITY}) {
    const auto o =
        only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", bad}})}}},
                          {{"eulerian", {0}}}));
    EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::fail) << bad;
  }
}

TEST(Checks, ALevelOfThePlanThatWasNotRunFails) {
  const Scene s = scene_with(bound_check);
  const auto o =
      only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", 1e-3}})}}},
                        {{"eulerian", {0, 1}}}));
  EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::fail);
  EXPECT_NE(o.detail.find("level 1 was not run"), std::string::npos) << o.detail;
}

TEST(Checks, ARunThatEndedOtherwiseThanExpectedFails) {
  const Scene s = scene_with(
      bound_check + std::string(R"(  - {metric: distortion_time, solver: lagrangian, above: 0.3}
)"));
  const SceneRuns runs = {
      {"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", 1e-3}}, "unstable")}},
      {"lagrangian", {run_of("lagrangian", 0, {{"distortion_time", 0.357}}, "unstable")}}};
  const auto out = judge_checks(s, runs, {{"eulerian", {0}}, {"lagrangian", {0}}});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].verdict(), CheckOutcome::Verdict::fail) << "eulerian is expected to end ok";
  EXPECT_NE(out[0].detail.find("expected ok"), std::string::npos) << out[0].detail;
  EXPECT_EQ(out[1].verdict(), CheckOutcome::Verdict::pass) << out[1].detail;
  const auto ended_ok =
      judge_checks(s, {{"lagrangian", {run_of("lagrangian", 0, {{"distortion_time", 0.357}})}}},
                   {{"lagrangian", {0}}});
  EXPECT_EQ(only(ended_ok).verdict(), CheckOutcome::Verdict::fail) << "expected unstable";
}

TEST(Checks, AChecksLevelsOutsideThePlanAreNotRun) {
  const Scene s =
      scene_with(R"(  - {metric: velocity_error_l2, solver: eulerian, level: 1, below: 1.0e-2}
)");
  const auto o =
      only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", 1e-3}})}}},
                        {{"eulerian", {0}}}));
  EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::not_run);
  EXPECT_TRUE(judge_checks(s, {}, {{"sph", {0}}}).empty()) << "a solver outside the plan";
}

TEST(Checks, AnOpenTargetMissedIsShownButAMissingOneFails) {
  const Scene s =
      scene_with(R"(  - {metric: velocity_error_l2, solver: eulerian, below: 1.0e-4, open: not yet}
)");
  const RunPlan plan = {{"eulerian", {0}}};
  const auto missed = only(judge_checks(
      s, {{"eulerian", {run_of("eulerian", 0, {{"velocity_error_l2", 1e-3}})}}}, plan));
  EXPECT_EQ(missed.verdict(), CheckOutcome::Verdict::missed_open);
  const auto absent = only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {})}}}, plan));
  EXPECT_EQ(absent.verdict(), CheckOutcome::Verdict::fail);
  const auto not_run = only(judge_checks(s, {}, plan));
  EXPECT_EQ(not_run.verdict(), CheckOutcome::Verdict::fail);
}

TEST(Checks, ABenchmarkMissIsReportedNotFailed) {
  const Scene s = scene_with(
      R"(  - {metric: cell_steps_per_second, solver: eulerian, kind: benchmark, above: 1.0e9}
)");
  const RunPlan plan = {{"eulerian", {0}}};
  const auto slow = only(judge_checks(
      s, {{"eulerian", {run_of("eulerian", 0, {{"cell_steps_per_second", 1e6}})}}}, plan));
  EXPECT_EQ(slow.verdict(), CheckOutcome::Verdict::missed_benchmark);
  EXPECT_FALSE(slow.counts_as_validation());
  const auto absent = only(judge_checks(s, {{"eulerian", {run_of("eulerian", 0, {})}}}, plan));
  EXPECT_EQ(absent.verdict(), CheckOutcome::Verdict::fail);
}

TEST(Checks, AnOrderFailsWhenALevelLacksTheMetric) {
  const Scene s = scene_with(R"(  - {metric: velocity_error_l2, solver: eulerian, order: 1.9}
)");
  const RunPlan plan = {{"eulerian", {0, 1}}};
  const auto second = only(judge_checks(s,
                                        {{"eulerian",
                                          {run_of("eulerian", 0, {{"velocity_error_l2", 4e-3}}),
                                           run_of("eulerian", 1, {{"velocity_error_l2", 1e-3}})}}},
                                        plan));
  EXPECT_EQ(second.verdict(), CheckOutcome::Verdict::pass) << second.detail;
  EXPECT_NEAR(second.value, 2.0, 1e-12);
  const auto gap = only(judge_checks(
      s,
      {{"eulerian",
        {run_of("eulerian", 0, {{"velocity_error_l2", 4e-3}}), run_of("eulerian", 1, {})}}},
      plan));
  EXPECT_EQ(gap.verdict(), CheckOutcome::Verdict::fail) << gap.detail;
}

TEST(Checks, ACrossCheckComparesTwoSolversValues) {
  const Scene s = scene_with(
      R"(  - {metric: kinetic_energy_decay_rate, solver: sph, against: eulerian, below: 0.05}
)");
  const RunPlan plan = {{"eulerian", {0, 1}}, {"sph", {0}}};
  SceneRuns runs = {{"eulerian",
                     {run_of("eulerian", 0, {{"kinetic_energy_decay_rate", 0.5}}),
                      run_of("eulerian", 1, {{"kinetic_energy_decay_rate", 0.8}})}},
                    {"sph", {run_of("sph", 0, {{"kinetic_energy_decay_rate", 0.82}})}}};
  const auto o = only(judge_checks(s, runs, plan));
  EXPECT_EQ(o.check.kind, CheckKind::cross);
  EXPECT_EQ(o.verdict(), CheckOutcome::Verdict::pass) << o.detail;
  EXPECT_NEAR(o.value, 0.02 / 0.8, 1e-12) << "against eulerian's finest level run";
  runs["sph"][0].summary.metrics["kinetic_energy_decay_rate"] = 0.5;
  EXPECT_EQ(only(judge_checks(s, runs, plan)).verdict(), CheckOutcome::Verdict::fail);
  runs.erase("eulerian");
  EXPECT_EQ(only(judge_checks(s, runs, plan)).verdict(), CheckOutcome::Verdict::fail)
      << "the other solver's run is missing";
  EXPECT_EQ(only(judge_checks(s, runs, {{"sph", {0}}})).verdict(), CheckOutcome::Verdict::not_run);
}

void write_samples(const std::filesystem::path& dir, double t, double u) {
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "samples.csv");
  out << "t,x,y,u,v\n";
  for (double time : {0.0, t}) {
    out << time << ",0.25,0.5," << (time == 0.0 ? 1.0 : u) << ",0\n";
    out << time << ",0.75,0.5," << (time == 0.0 ? 1.0 : u) << ",0\n";
  }
}

TEST(Checks, VelocityDifferenceComparesSampledFieldsAtSharedTimes) {
  const Scene s = scene_with(
      R"(  - {metric: velocity_difference_l2, solver: sph, against: eulerian, below: 0.05}
)");
  const auto root = std::filesystem::temp_directory_path() / "parallax-test-checks";
  std::filesystem::remove_all(root);
  write_samples(root / "e", 0.1, 0.50);
  write_samples(root / "s", 0.1, 0.53);
  EXPECT_NEAR(velocity_difference_l2(s, root / "s", root / "e"), 0.03, 1e-12)
      << "RMS difference over the points, in units of U = 1";
  SceneRuns runs = {{"eulerian", {run_of("eulerian", 0, {})}}, {"sph", {run_of("sph", 0, {})}}};
  runs["eulerian"][0].dir = root / "e", runs["sph"][0].dir = root / "s";
  const RunPlan plan = {{"eulerian", {0}}, {"sph", {0}}};
  EXPECT_EQ(only(judge_checks(s, runs, plan)).verdict(), CheckOutcome::Verdict::pass);
  write_samples(root / "s", 0.1, 0.60);
  EXPECT_EQ(only(judge_checks(s, runs, plan)).verdict(), CheckOutcome::Verdict::fail);
  write_samples(root / "s", 0.2, 0.50);  // only t = 0 shared, where they agree
  EXPECT_NEAR(velocity_difference_l2(s, root / "s", root / "e"), 0.0, 1e-15);
  std::filesystem::remove(root / "s" / "samples.csv");
  const auto missing = only(judge_checks(s, runs, plan));
  EXPECT_EQ(missing.verdict(), CheckOutcome::Verdict::fail);
  EXPECT_NE(missing.detail.find("share no sampled velocity"), std::string::npos) << missing.detail;
}

TEST(Checks, SceneRulesForChecks) {
  EXPECT_THROW(scene_with("  - {metric: velocity_error_l2, below: 1.0}\n"), InputError)
      << "a check names its solver";
  EXPECT_THROW(scene_with("  - {metric: velocity_error_l2, solver: sph, against: sph, below: 1}\n"),
               InputError);
  EXPECT_THROW(scene_with("  - {metric: velocity_difference_l2, solver: sph, below: 1}\n"),
               InputError)
      << "a field difference needs a solver to compare with";
  EXPECT_THROW(
      scene_with("  - {metric: velocity_error_l2, solver: sph, against: eulerian, order: 1}\n"),
      InputError);
  EXPECT_THROW(scene_with("  - {metric: velocity_error_l2, solver: sph, kind: cross, below: 1}\n"),
               InputError);
  EXPECT_THROW(
      scene_with("  - {metric: velocity_error_l2, solver: sph, kind: validated, below: 1}\n"),
      InputError);
  EXPECT_THROW(scene_with("  - {metric: velocity_error_l2, solver: sph, against: eulerian, "
                          "against_level: 5, below: 1}\n"),
               InputError);
  const Scene s =
      scene_with("  - {metric: divergence_max, solver: eulerian, kind: residual, below: 1}\n");
  EXPECT_EQ(s.checks.at(0).kind, CheckKind::residual);
  EXPECT_EQ(s.solver("lagrangian")->expect, "unstable");
  EXPECT_EQ(s.solver("eulerian")->expect, "ok");
}

}  // namespace
}  // namespace parallax
