#pragma once
// Running the parallax binary under mpirun from a test and comparing the summary.json metrics of
// runs on other rank counts: 2 ranks against 1, and a run stopped after k steps on N ranks and
// continued with --restart on M. The solver's test (tests/<solver>/test_mpi.cpp) names the scenes
// and which rule judges each of its metrics.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/summary.h"
#include "tests/scene_checks.h"

namespace parallax::mpi_testing {

inline bool have_mpirun() {
  return std::system("command -v mpirun > /dev/null 2>&1") == 0;
}

// Runs `parallax <command>` on `ranks` processes, its output into `<log>`; returns the shell's
// status. The MPI environment of this (singleton) test process is removed so that mpirun starts
// afresh.
inline int mpirun_parallax(int ranks, const std::string& command,
                           const std::filesystem::path& log) {
  std::filesystem::create_directories(log.parent_path());
  const std::string script = log.string() + ".sh";
  std::ofstream(script) << fmt::format(
      "for v in $(env | grep -oE '^(OMPI|PMIX|OPAL|PRTE)_[A-Za-z0-9_]*'); do unset $v; done\n"
      "mpirun --allow-run-as-root --oversubscribe -n {} {} {} > {} 2>&1\n",
      ranks, PARALLAX_BINARY, command, log.string());
  return std::system(("sh " + script).c_str());
}

// Where the runs of `solver` go.
inline std::filesystem::path scratch(const std::string& solver) {
  return scene_testing::scratch(solver, "mpi");
}

inline std::string run_command(const std::string& solver, const std::string& scene,
                               const std::string& args, const std::filesystem::path& dir) {
  return fmt::format("run {} --solver {} {} --out {} --quiet --no-fields",
                     scene_testing::case_file(scene), solver, args, dir.string());
}

// A run of the scene on `ranks` processes into scratch(solver) / "<name>-n<ranks>": the shell's
// status, the log and the summary.
struct MpiRun {
  int status;
  std::filesystem::path log;
  Summary summary;
};

inline MpiRun run_on(const std::string& solver, int ranks, const std::string& scene,
                     const std::string& args, const std::string& name) {
  const auto dir = scratch(solver) / fmt::format("{}-n{}", name, ranks);
  std::filesystem::remove_all(dir);
  const std::filesystem::path log = dir.string() + ".log";
  const int status = mpirun_parallax(ranks, run_command(solver, scene, args, dir), log);
  return {status, log, read_summary(dir / "summary.json")};
}

// --- 2 ranks against 1 -------------------------------------------------------------------------

// A solver's own judgement of metric `name` (`a` on 1 rank, `b` on 2); returns whether it judged it
// (else the metric is held to the default relative bound).
using Judge = std::function<bool(const std::string& name, double a, double b)>;

// Expects both runs "ok", the same step count and each metric (but the wall-clock rates and those
// `skip` names) within `relative` of the larger, unless `judge` takes it; `what` prefixes the
// messages.
inline void expect_same_metrics(const Summary& one, const Summary& two, double relative,
                                const std::string& what, const Judge& judge,
                                const std::function<bool(const std::string&)>& skip = {}) {
  ASSERT_EQ(one.status, "ok") << one.message;
  ASSERT_EQ(two.status, "ok") << two.message;
  EXPECT_EQ(two.mpi_ranks, 2);
  EXPECT_EQ(one.steps, two.steps);
  for (const auto& [name, a] : one.metrics) {
    if (name.ends_with("_per_second")) continue;  // wall-clock throughput
    if (skip && skip(name)) continue;
    ASSERT_TRUE(two.metrics.count(name)) << what << name;
    const double b = two.metrics.at(name);
    if (judge(name, a, b)) continue;
    EXPECT_NEAR(a, b, relative * std::max(std::abs(a), std::abs(b))) << what << name;
  }
}

// --- Restarts across rank counts ---------------------------------------------------------------

// Runs the scene stopped after `stop` steps on `first` ranks, then continues it with --restart on
// `second` ranks; returns the final summary.
inline Summary stop_and_restart(const std::string& solver, const std::string& scene,
                                const std::string& args, const std::string& tag, long stop,
                                int first, int second) {
  const auto dir = scratch(solver) / fmt::format("{}-{}-n{}-then-n{}", scene, tag, first, second);
  std::filesystem::remove_all(dir);
  mpirun_parallax(
      first, run_command(solver, scene, args, dir) + fmt::format(" --stop-after-steps {}", stop),
      dir.string() + "-first.log");
  const Summary stopped = read_summary(dir / "summary.json");
  EXPECT_EQ(stopped.status, "stopped") << "the run was not stopped: " << dir;
  EXPECT_NE(stopped.message.find("stopped after step"), std::string::npos) << stopped.message;
  EXPECT_EQ(stopped.steps, stop) << stopped.message;
  EXPECT_EQ(stopped.mpi_ranks, first);
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.h5")) << dir;
  const std::filesystem::path log = dir.string() + "-restart.log";
  EXPECT_EQ(mpirun_parallax(second,
                            fmt::format("run --restart {} --quiet --no-fields", dir.string()), log),
            0)
      << "see " << log;
  return read_summary(dir / "summary.json");
}

// How a restarted run's metric is compared with an uninterrupted run's; the solver's test says
// which metric takes which rule, and why.
enum class Rule {
  relative,  // |a - b| <= 1e-12 max(|a|, |b|)
  // A small number in units of a scale of the solution (an error against the exact solution, a
  // drift, a residual): the solution's relative round-off (1e-16) is a much larger relative change
  // of it, so it is held to 1e-12 in its own units, |a - b| <= 1e-12 max(1, |a|).
  solution_units,
  // In its own units as solution_units, but to 1e-8: a metric of a pressure that amplifies
  // round-off (the lagrangian's, tests/lagrangian/test_mpi.cpp).
  pressure,
};

using RuleOf = Rule (*)(const std::string& metric);

// Expects the restarted run to have the reference's step count and each metric (but the wall-clock
// rates) within its rule (above); prints the largest difference of each rule (of the pressure's
// only where a metric takes it).
inline void expect_restart_within(const Summary& restarted, const Summary& reference,
                                  const std::string& what, RuleOf rule) {
  ASSERT_EQ(restarted.status, "ok") << what << ": " << restarted.message;
  ASSERT_EQ(reference.status, "ok") << what << ": " << reference.message;
  EXPECT_EQ(restarted.steps, reference.steps) << what;
  EXPECT_NEAR(restarted.time, reference.time, 1e-12 * std::max(1.0, reference.time)) << what;
  double worst[3] = {0, 0, 0};
  std::string worst_name[3];
  for (const auto& [name, a] : reference.metrics) {
    if (name.ends_with("_per_second")) continue;  // wall-clock throughput
    ASSERT_TRUE(restarted.metrics.count(name)) << what << ": " << name;
    const double b = restarted.metrics.at(name);
    if (std::isnan(a)) {  // not computable (say, a gauge crossing once) on both
      EXPECT_TRUE(std::isnan(b)) << what << ": " << name;
      continue;
    }
    const Rule r = rule(name);
    const double d = r == Rule::relative
                         ? (a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b)))
                         : std::abs(a - b) / std::max(1.0, std::abs(a));
    const int i = static_cast<int>(r);
    if (worst_name[i].empty() || d > worst[i]) worst[i] = d, worst_name[i] = name;
    EXPECT_LE(d, r == Rule::pressure ? 1e-8 : 1e-12)
        << what << ": " << name << " " << a << " " << b;
  }
  const std::string pressure =
      worst_name[2].empty() ? "" : fmt::format(", pressure {:.3g} ({})", worst[2], worst_name[2]);
  std::printf("%s: largest difference relative %.3g (%s), in solution units %.3g (%s)%s\n",
              what.c_str(), worst[0], worst_name[0].c_str(), worst[1], worst_name[1].c_str(),
              pressure.c_str());
}

// Given the uninterrupted runs `one` and `two` (1 and 2 ranks) of the scene, stops it after `stop`
// steps on 2 ranks and continues on 1, and stops it on 1 and continues on 2; expects each
// restarted run within the rules of both uninterrupted runs, and those of each other. `what`
// prefixes the comparisons' names.
inline void expect_restarts_across_ranks(const std::string& solver, const Summary& one,
                                         const Summary& two, const std::string& scene,
                                         const std::string& args, const std::string& tag, long stop,
                                         RuleOf rule, const std::string& what) {
  EXPECT_EQ(one.mpi_ranks, 1);
  EXPECT_EQ(two.mpi_ranks, 2);
  const Summary two_then_one = stop_and_restart(solver, scene, args, tag, stop, 2, 1);
  const Summary one_then_two = stop_and_restart(solver, scene, args, tag, stop, 1, 2);
  EXPECT_EQ(two_then_one.mpi_ranks, 1);
  EXPECT_EQ(one_then_two.mpi_ranks, 2);
  expect_restart_within(two, one, what + "2 ranks against 1 (no restart)", rule);
  expect_restart_within(two_then_one, one, what + "2 -> 1 ranks against 1", rule);
  expect_restart_within(two_then_one, two, what + "2 -> 1 ranks against 2", rule);
  expect_restart_within(one_then_two, one, what + "1 -> 2 ranks against 1", rule);
  expect_restart_within(one_then_two, two, what + "1 -> 2 ranks against 2", rule);
}

}  // namespace parallax::mpi_testing
