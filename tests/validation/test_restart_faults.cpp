// Restarts that must reproduce an uninterrupted run bitwise, for every solver: the faults that
// scripts/kill-harness.py found (issue 25), each kept here as a regression test.
//  - monitor.csv kept 12 digits, and a restart reads its rows back: metrics computed from the log
//    (kinetic_energy_decay_rate_native, surface_elevation_error, phase_speed_error) differed in the
//    last digits;
//  - SPH's neighbours_per_particle counted only the steps since the restart (absent after a
//    restart from the final checkpoint);
//  - the label solver's vorticity scheme refactored its Newton Jacobian after a restart where the
//    uninterrupted run reused an earlier LU: newton_iterations_mean and jacobian_factorizations
//    differed;
//  - a restart from the checkpoint written at t = 0 with output.checkpoint_interval took that
//    checkpoint again as its next event: a step of length zero;
//  - a restart rewrote monitor.csv in place: killed before its next checkpoint, it left a
//    truncated file and the next restart lost rows;
//  - a fresh run in the directory of an attempt killed before its first checkpoint rewrote the
//    field files that attempt's fields.xdmf still listed.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/errors.h"
#include "core/grid.h"
#include "core/output.h"
#include "core/run.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"

namespace parallax {
namespace {

struct Case {
  const char* name;
  const char* scene;
  const char* solver;
  std::vector<std::string> overrides;
};

std::ostream& operator<<(std::ostream& o, const Case& c) {
  return o << c.name;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> list = {
      {"exact", "taylor-green-2d", "exact", {"output.checkpoint_interval=0.05"}},
      {"eulerian", "taylor-green-2d", "eulerian", {"output.checkpoint_interval=0.05"}},
      {"sph", "taylor-green-2d", "sph", {"output.checkpoint_interval=0.05"}},
      {"spectral",
       "taylor-green-2d",
       "spectral",
       {"solvers.spectral.levels=[{cells: [32, 32]}]", "output.checkpoint_interval=0.05"}},
      {"lagrangian_q2",
       "gerstner-deep-period",
       "lagrangian",
       {"time.periods=0.5", "output.checkpoint_interval=0.05"}},
      {"lagrangian_spectral",
       "gerstner-deep-compare",
       "lagrangian",
       {"time.periods=0.5", "output.checkpoint_interval=0.05"}}};
  return list;
}

Scene load(const Case& c) {
  return load_scene_file(
      std::string(PARALLAX_SOURCE_DIR) + "/validation/cases/" + c.scene + ".yaml", c.overrides);
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "parallax-test-restart-faults" / name;
  std::filesystem::remove_all(dir);
  return dir;
}

RunOptions quiet(const std::filesystem::path& dir) {
  RunOptions o;
  o.out_dir = dir;
  o.progress = o.header = false;
  o.write_fields = false;
  o.run_metrics = run_metrics;
  return o;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool wall_clock(const std::string& name) {
  return name.ends_with("_per_second") || name.ends_with("_seconds");
}

// Every metric but the wall-clock ones, bit for bit (NaN included).
void expect_same_metrics(const Summary& got, const Summary& want) {
  std::set<std::string> names;
  for (const auto& [k, v] : got.metrics) names.insert(k);
  for (const auto& [k, v] : want.metrics) names.insert(k);
  for (const std::string& k : names) {
    if (wall_clock(k)) continue;
    const auto a = got.metrics.find(k), b = want.metrics.find(k);
    if (a == got.metrics.end() || b == want.metrics.end()) {
      ADD_FAILURE() << k << " is in only one of the two runs' metrics";
      continue;
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a->second), std::bit_cast<std::uint64_t>(b->second))
        << k << ": " << fmt::format("{:.17g}, uninterrupted {:.17g}", a->second, b->second);
  }
}

class RestartFaults : public ::testing::TestWithParam<Case> {};

TEST_P(RestartFaults, StoppedAndRestartedRunEqualsTheUninterruptedOneBitwise) {
  const Case& c = GetParam();
  const Scene scene = load(c);
  const auto root = fresh_dir(c.name);
  auto whole_solver = make_solver(c.solver);
  const RunResult whole = run(scene, *whole_solver, quiet(root / "whole"));
  ASSERT_EQ(whole.summary.status, "ok") << whole.summary.message;
  ASSERT_GE(whole.summary.steps, 4);

  RunOptions first = quiet(root / "split");
  first.stop_after_steps = whole.summary.steps / 2;
  auto part = make_solver(c.solver);
  const RunResult stopped = run(scene, *part, first);
  ASSERT_EQ(stopped.summary.steps, whole.summary.steps / 2) << stopped.summary.message;

  RunOptions second = quiet(root / "split");
  second.restart = true;
  auto resumed = make_solver(c.solver);
  const RunResult b = run(scene, *resumed, second);
  ASSERT_EQ(b.summary.status, "ok") << b.summary.message;
  EXPECT_EQ(b.summary.steps, whole.summary.steps);
  EXPECT_EQ(b.summary.time, whole.summary.time);
  expect_same_metrics(b.summary, whole.summary);
  EXPECT_EQ(read_file(root / "split" / "monitor.csv"), read_file(root / "whole" / "monitor.csv"));

  // A run killed after its final checkpoint, before it exited, restarts from that checkpoint: no
  // step left to take, and the same summary.
  auto again = make_solver(c.solver);
  const RunResult c2 = run(scene, *again, second);
  ASSERT_EQ(c2.summary.status, "ok") << c2.summary.message;
  EXPECT_EQ(c2.summary.steps, whole.summary.steps);
  expect_same_metrics(c2.summary, whole.summary);
  EXPECT_EQ(read_file(root / "split" / "monitor.csv"), read_file(root / "whole" / "monitor.csv"));
}

INSTANTIATE_TEST_SUITE_P(EverySolver, RestartFaults, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// A run that dies after its first checkpoint (the one at t = 0 that output.checkpoint_interval
// schedules) and before the next restarts from it: the schedule's t = 0 event is taken once.
TEST(RestartFaults, RestartFromTheCheckpointAtTimeZero) {
  const Case c{
      "t0", "taylor-green-2d", "exact", {"output.checkpoint_interval=0.25", "output.interval=0.1"}};
  const Scene scene = load(c);
  const auto root = fresh_dir("t0");
  auto whole_solver = make_solver(c.solver);
  const RunResult whole = run(scene, *whole_solver, quiet(root / "whole"));
  ASSERT_EQ(whole.summary.status, "ok") << whole.summary.message;

  // The crash: at the first output after t = 0 (0.1 s), before the checkpoint at 0.25 s.
  RunOptions first = quiet(root / "crashed");
  first.on_output = [](const Solver&, double t) {
    if (t > 0.0) throw SolverFailure("a simulated crash");
  };
  auto crashed = make_solver(c.solver);
  const RunResult dead = run(scene, *crashed, first);
  ASSERT_EQ(dead.summary.status, "failed");

  RunOptions second = quiet(root / "crashed");
  second.restart = true;
  auto resumed = make_solver(c.solver);
  const RunResult b = run(scene, *resumed, second);
  ASSERT_EQ(b.summary.status, "ok") << b.summary.message;
  EXPECT_EQ(b.summary.steps, whole.summary.steps);
  expect_same_metrics(b.summary, whole.summary);
  EXPECT_EQ(read_file(root / "crashed" / "monitor.csv"), read_file(root / "whole" / "monitor.csv"));
}

// monitor.csv's rows up to the restart point are on disk at every moment of a restarted run: the
// restart rewrote the file in place, and a kill before the next checkpoint (the rows reach the
// disk a buffer at a time) left its first few kilobytes only; the next restart then lost the rows
// between those and its checkpoint. Looked at here at the restarted run's first output, one step
// after the restart, when the in-place rewrite had not reached the disk in full.
TEST(RestartFaults, MonitorRowsStayOnDiskWhileARestartRewritesThem) {
  const Case c{"monitor", "taylor-green-2d", "exact", {"output.interval=0.1"}};
  const Scene scene = load(c);
  const auto root = fresh_dir("monitor");
  auto whole_solver = make_solver(c.solver);
  RunOptions whole_options = quiet(root / "whole");
  whole_options.level = 1;
  const RunResult whole = run(scene, *whole_solver, whole_options);
  ASSERT_EQ(whole.summary.status, "ok") << whole.summary.message;
  ASSERT_EQ(whole.summary.steps, 200);  // dt = 0.005 s: 0.595 s is one step before an output

  RunOptions first = quiet(root / "split");
  first.level = 1;
  first.stop_after_steps = 119;
  auto part = make_solver(c.solver);
  ASSERT_EQ(run(scene, *part, first).summary.status, "stopped");
  const std::string kept = read_file(root / "split" / "monitor.csv");
  ASSERT_GT(kept.size(), 8192u);  // more than a stream buffer's worth of rows

  RunOptions second = quiet(root / "split");
  second.level = 1;
  second.restart = true;
  bool looked = false;
  second.on_output = [&](const Solver&, double) {
    if (looked) return;
    looked = true;
    const std::string now = read_file(root / "split" / "monitor.csv");
    EXPECT_GE(now.size(), kept.size());
    EXPECT_TRUE(now.compare(0, kept.size(), kept) == 0)
        << "monitor.csv holds " << now.size() << " bytes, not the " << kept.size()
        << " of the rows before the restart";
  };
  auto resumed = make_solver(c.solver);
  const RunResult b = run(scene, *resumed, second);
  ASSERT_TRUE(looked);
  ASSERT_EQ(b.summary.status, "ok") << b.summary.message;
  EXPECT_EQ(read_file(root / "split" / "monitor.csv"), read_file(root / "whole" / "monitor.csv"));
}

// A fresh run started again in the directory of an attempt killed before its first checkpoint
// rewrites fields/000000.h5: the earlier attempt's fields.xdmf listed it while it was being
// rewritten (a kill then left an index naming a truncated file). Its index is emptied first now.
TEST(RestartFaults, AFreshRunEmptiesAnEarlierAttemptsIndexBeforeRewritingItsFiles) {
  const auto dir = fresh_dir("fresh-index");
  const CartesianGrid grid = CartesianGrid::uniform(2, Vec(0, 0, 0), Vec(1, 1, 0), {4, 4, 1});
  const std::vector<double> p(16, 1.0);
  const FieldView fields[] = {{"pressure", Centering::cell, 1, p}};
  const auto write_one = [&](FieldSeries& series) {
    Output out = series.begin(0.0, 0);
    out.cartesian("grid", grid, Block::whole({4, 4, 1}), fields);
    series.commit(out);
  };
  {
    FieldSeries attempt(dir);
    write_one(attempt);
  }
  ASSERT_NE(read_file(dir / "fields.xdmf").find("fields/000000.h5"), std::string::npos);
  FieldSeries again(dir);  // what a fresh run does before its first output
  EXPECT_EQ(read_file(dir / "fields.xdmf").find("DataItem"), std::string::npos)
      << "the earlier attempt's fields.xdmf still lists the files the new run overwrites";
  EXPECT_EQ(read_file(dir / "fields" / "index.json").find("000000.h5"), std::string::npos);
  write_one(again);
  EXPECT_NE(read_file(dir / "fields.xdmf").find("fields/000000.h5"), std::string::npos);
}

}  // namespace
}  // namespace parallax
