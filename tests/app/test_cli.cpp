// The parallax command as a user meets it: help, exit codes (0 ok, 1 bad input, 2 run failed or
// unstable), one-line error messages, interruption by a signal and restart.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/summary.h"
#include "tests/app/shell.h"
#include "validation/child_run.h"

namespace parallax {
namespace {

using app_testing::parallax;
using app_testing::Result;
using app_testing::scene;
using app_testing::shell;

std::filesystem::path fresh(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("parallax_cli_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* command : {"", "run", "info", "bench", "report"}) {
    SCOPED_TRACE(command);
    const Result r = parallax(std::string(command) + " --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
}

TEST(Cli, InfoPrintsTheGroupsTermsAndBounds) {
  const Result r = parallax("info " + scene("gerstner-deep"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("kA         = 0.3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dispersion = 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("independent groups"), std::string::npos);
  EXPECT_NE(r.output.find("closed-form solution"), std::string::npos);
}

// A run refused before its first step (a Courant number above the scheme's, a fixed step above the
// stable one) exits 1 and leaves no run directory; info prints the same refusal for each level.
TEST(Cli, RefusedRunCreatesNothingAndInfoPrintsTheRefusal) {
  const std::string tg = scene("taylor-green-2d");
  const std::string courant = "the eulerian solver refuses level 0: 'time.cfl' = 5 is above 1";
  const auto dir = fresh("refused");
  const Result run =
      parallax("run " + tg + " --solver eulerian --set time.cfl=5 --out " + dir.string());
  EXPECT_EQ(run.code, 1) << run.output;
  EXPECT_NE(run.output.find(courant), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
  const Result step =
      parallax("run " + tg + " --solver eulerian --set time.dt=0.05 --out " + dir.string());
  EXPECT_EQ(step.code, 1) << step.output;
  EXPECT_NE(step.output.find("exceeds the eulerian solver's stable step"), std::string::npos)
      << step.output;
  EXPECT_FALSE(std::filesystem::exists(dir));

  const Result info = parallax("info --set time.cfl=5 " + tg);
  EXPECT_EQ(info.code, 0) << info.output;  // other solvers still run it
  EXPECT_NE(info.output.find("run refuses it: "), std::string::npos) << info.output;
  EXPECT_NE(info.output.find(courant), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("the eulerian solver refuses level 1"), std::string::npos);
  // The message is run's, word for word.
  const auto line_end = run.output.find('\n', run.output.find(courant));
  const auto line_start = run.output.rfind(tg, run.output.find(courant));
  ASSERT_NE(line_start, std::string::npos) << run.output;
  EXPECT_NE(info.output.find(run.output.substr(line_start, line_end - line_start)),
            std::string::npos)
      << info.output;
  // Refused by every solver at every level: info exits 1 too.
  const Result none = parallax("info --set time.dt=0.05 " + tg);
  EXPECT_EQ(none.code, 1) << none.output;
  EXPECT_NE(none.output.find("exceeds the sph solver's stable step"), std::string::npos);
}

// The terms info lists are those the run header prints: both are read from built components.
TEST(Cli, InfoListsTheTermsTheRunBuilds) {
  const auto block = [](const std::string& text, const std::string& from, const std::string& to) {
    const auto start = text.find(from);
    if (start == std::string::npos) return std::string("(missing '" + from + "')");
    const auto begin = text.find("  terms built:\n", start);
    if (begin == std::string::npos) return std::string("(no terms after '" + from + "')");
    return text.substr(begin, text.find(to, begin) - begin);
  };
  for (const char* solver : {"eulerian", "lagrangian", "exact"}) {
    SCOPED_TRACE(solver);
    const std::string set = " --set solvers.eulerian.pressure_solver=multigrid";
    const Result info = parallax("info " + scene("taylor-green-2d") + set);
    ASSERT_EQ(info.code, 0) << info.output;
    const auto dir = fresh(std::string("terms-") + solver);
    const Result run = parallax("run " + scene("taylor-green-2d") + set + " --solver " + solver +
                                " --no-fields --stop-after-steps 1 --out " + dir.string());
    const std::string built = block(run.output, "parallax ", "  stability bounds:");
    EXPECT_EQ(block(info.output, std::string("\n") + solver + ":\n", "  level 0"), built);
    if (std::string(solver) == "eulerian") {
      EXPECT_NE(built.find("matrix-free multigrid"), std::string::npos) << built;
    }
  }
}

TEST(Cli, BadInputExitsOneWithTheFileLineAndKey) {
  const auto dir = fresh("bad");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cylinder.yaml") << "name: c\nfluid:\n  density: 1\n  viscosty: 0.1\n";
  const Result r = parallax("run " + (dir / "cylinder.yaml").string() + " --solver exact");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("cylinder.yaml:4:3: unknown key 'viscosty' in 'fluid' (did you mean "
                          "'viscosity'?)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(parallax("run " + scene("taylor-green-2d") + " --solver exactly").code, 1);
  EXPECT_EQ(parallax("run " + scene("taylor-green-2d") + " --solver exact --level 9").code, 1);
  EXPECT_EQ(parallax("run " + scene("cavity-re100") + " --solver exact").code, 1);
  EXPECT_EQ(
      parallax("run " + scene("taylor-green-2d") + " --solver exact --set fluid.density=-1").code,
      1);
  EXPECT_EQ(parallax("frobnicate").code, 1);
}

// Rough edges a new user met (issue 25): a tab in a scene, a directory given as the scene, a
// negative level: each a one-line error that says what is wrong, exit code 1.
TEST(Cli, CommonMistakesGetMessagesThatSayWhatIsWrong) {
  const auto dir = fresh("mistakes");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tab.yaml") << "name: t\nfluid:\n\tdensity: 1\n";
  const Result tab = parallax("run " + (dir / "tab.yaml").string() + " --solver exact");
  EXPECT_EQ(tab.code, 1);
  EXPECT_NE(tab.output.find("line 3 column 1 holds a tab"), std::string::npos) << tab.output;
  const Result directory = parallax("info " + dir.string());
  EXPECT_EQ(directory.code, 1);
  EXPECT_NE(directory.output.find("is a directory, not a scene file"), std::string::npos)
      << directory.output;
  const Result level = parallax("run " + scene("taylor-green-2d") + " --solver exact --level -1");
  EXPECT_EQ(level.code, 1);
  EXPECT_NE(level.output.find("a level is an index 0, 1, 2"), std::string::npos) << level.output;
  EXPECT_EQ(level.output.find("179769313486231570"), std::string::npos) << level.output;
}

TEST(Cli, ExactRunWritesTheOutputLayout) {
  const auto dir = fresh("exact");
  const Result r =
      parallax("run " + scene("gerstner-deep") + " --solver exact --quiet --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"fields.xdmf", "monitor.csv", "summary.json", "checkpoint.h5"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const Summary s = read_summary(dir / "summary.json");
  EXPECT_EQ(s.status, "ok");
  EXPECT_NEAR(s.groups.at("kA"), 0.3, 1e-12);
}

// A flow that blows up between monitor rows, its stable step collapsing (Gerstner's wave under air
// in the two-phase Eulerian solver, whose non-conservative convection cannot hold the density
// ratio 833: eulerian/two_phase.h) stops unstable with its reason, keeping the fields written
// before the blow-up.
TEST(Cli, ABlownUpFlowStopsUnstableAndKeepsItsEarlierFields) {
  const auto dir = fresh("blow_up");
  const Result r = parallax("run " + scene("gerstner-deep") +
                            " --solver eulerian --quiet --set 'domain.box=[[0.0, -1.0], [1.0, "
                            "0.5]]' --set 'fluid.above={density: 1.2}' --set "
                            "'solvers.eulerian.levels=[{cells: [32, 48]}]' --out " +
                            dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("the stable time step fell to"), std::string::npos) << r.output;
  const Summary s = read_summary(dir / "summary.json");
  EXPECT_EQ(s.status, "unstable");
  EXPECT_GT(s.time, 0.8);
  EXPECT_LT(s.time, 2.0);
  std::ifstream xdmf(dir / "fields.xdmf");
  std::stringstream text;
  text << xdmf.rdbuf();
  for (const char* t : {"Time Value=\"0\"", "Time Value=\"0.4\"", "Time Value=\"0.8\""}) {
    EXPECT_NE(text.str().find(t), std::string::npos) << t;
  }
}

TEST(Cli, InterruptedRunKeepsItsWorkAndRestarts) {
  const auto dir = fresh("signal");
  const std::string args = "run " + scene("taylor-green-2d") +
                           " --solver exact --quiet --no-fields --set time.end=1e5 --out " +
                           dir.string();
  const pid_t child = fork();
  if (child == 0) {
    execl("/bin/sh", "sh", "-c",
          (std::string("exec ") + PARALLAX_BINARY + " " + args + " >/dev/null 2>&1").c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const Summary s = read_summary(dir / "summary.json");
  EXPECT_EQ(s.status, "interrupted");
  EXPECT_NE(s.message.find("interrupted by signal 15"), std::string::npos) << s.message;
  EXPECT_GT(s.steps, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.h5"));
  // The restart continues from the checkpoint; stop it again right away to keep the test short.
  const Result again = parallax("run --restart " + dir.string() + " --quiet --stop-after-steps " +
                                std::to_string(s.steps + 5));
  EXPECT_EQ(again.code, 0);  // a stop that was asked for ends the command well
  const Summary t = read_summary(dir / "summary.json");
  EXPECT_EQ(t.status, "stopped");
  EXPECT_EQ(t.steps, s.steps + 5);
  EXPECT_NE(t.message.find("stopped after step"), std::string::npos);
}

// No silent overwrite (issue 25): run refuses a directory that holds a finished run, naming it,
// and one that holds a checkpoint to continue; --force replaces the old run's files (a stale field
// file with them); bench starts each run in a fresh directory (what was there goes).
TEST(Cli, RunRefusesToOverwriteARunUnlessForced) {
  const auto dir = fresh("overwrite");
  const std::string run = "run " + scene("taylor-green-2d") + " --solver exact -q --out " +
                          dir.string() + " --set time.end=0.2";
  ASSERT_EQ(parallax(run).code, 0);
  std::ofstream(dir / "fields" / "999999.h5") << "stale";
  const Result again = parallax(run);
  EXPECT_EQ(again.code, 1) << again.output;
  EXPECT_NE(again.output.find(dir.string() + ": the output directory holds a finished run"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("--force"), std::string::npos) << again.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "fields" / "999999.h5"));  // refused: nothing touched
  const Result forced = parallax(run + " --force");
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "fields" / "999999.h5"));

  // A run stopped with its checkpoint (no summary of a finished run): refused too, pointing to
  // --restart.
  const auto stopped = fresh("overwrite-stopped");
  const std::string begin = "run " + scene("taylor-green-2d") + " --solver exact -q --out " +
                            stopped.string() + " --stop-after-steps 3";
  ASSERT_EQ(parallax(begin).code, 0);
  std::filesystem::remove(stopped / "summary.json");
  const Result over = parallax(begin);
  EXPECT_EQ(over.code, 1) << over.output;
  EXPECT_NE(over.output.find("a run that can continue (checkpoint.h5)"), std::string::npos)
      << over.output;
  EXPECT_NE(over.output.find("--restart " + stopped.string()), std::string::npos) << over.output;

  const auto bench = fresh("overwrite-bench");
  const auto leftover = bench / "taylor-green-2d" / "exact-L0" / "r0" / "leftover.txt";
  std::filesystem::create_directories(leftover.parent_path());
  std::ofstream(leftover) << "from an earlier bench";
  const Result b = parallax("bench " + scene("taylor-green-2d") +
                            " --solvers exact --levels 0 --repeat 1 --no-figures "
                            "--set time.end=0.05 --out " +
                            bench.string());
  EXPECT_EQ(b.code, 0) << b.output;
  EXPECT_FALSE(std::filesystem::exists(leftover));
  EXPECT_TRUE(std::filesystem::exists(leftover.parent_path() / "summary.json"));
}

// bench --ranks N spreads each run of a distributed solver over N ranks through mpirun, and keeps
// the others on one; bench itself under mpirun is refused with a message instead of a crash.
TEST(Cli, BenchRunsDistributedSolversOnTheRanksAskedFor) {
  const auto dir = fresh("bench_ranks");
  const Result r = parallax("bench " + scene("taylor-green-2d") +
                            " --solvers eulerian,exact --levels 0 --repeat 1 --ranks 2 "
                            "--no-figures --set time.end=0.05 --out " +
                            dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const Summary eulerian = read_summary(dir / "taylor-green-2d/eulerian-L0/r0/summary.json");
  const Summary exact = read_summary(dir / "taylor-green-2d/exact-L0/r0/summary.json");
  EXPECT_EQ(eulerian.status, "ok") << eulerian.message;
  EXPECT_EQ(eulerian.mpi_ranks, 2);
  EXPECT_EQ(exact.mpi_ranks, 1);
  std::ifstream csv(dir / "bench.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",ranks,"), std::string::npos) << header;

  const Result nested =
      shell(mpirun_prefix(2) + PARALLAX_BINARY + " bench " + scene("taylor-green-2d") +
            " --solvers exact --levels 0 --repeat 1 --no-figures --out " +
            (dir / "under_mpirun").string());
  EXPECT_NE(nested.code, 0) << nested.output;
  EXPECT_NE(nested.output.find("without it"), std::string::npos) << nested.output;
}

// The lines of bench's table: from its first "scene " line to the "bench.csv:" line.
std::vector<std::string> table_lines(const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("scene ", 0) == 0) inside = true;
    if (line.rfind("bench.csv:", 0) == 0) break;
    if (inside) lines.push_back(line);
  }
  return lines;
}

// The label solver stops unstable on Taylor-Green by design (its grid tangles at t = 0.36 s) and
// the scene says so (solvers.lagrangian.expect): a measured result, shown as such, bench exits 0;
// its table stays within 120 columns and ends with the solver with the best error for its cost.
TEST(Cli, BenchShowsAnExpectedUnstableStopAsAResult) {
  const auto dir = fresh("bench_expected");
  const Result r = parallax("bench " + scene("taylor-green-2d") +
                            " --solvers lagrangian,eulerian,exact --levels 0 --repeat 1 "
                            "--no-figures --out " +
                            dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("unstable (expected)"), std::string::npos) << r.output;
  const auto lines = table_lines(r.output);
  ASSERT_FALSE(lines.empty()) << r.output;
  for (const auto& line : lines) EXPECT_LE(line.size(), 120u) << line;
  EXPECT_NE(r.output.find("best for cost: eulerian"), std::string::npos) << r.output;
  const Summary labels = read_summary(dir / "taylor-green-2d/lagrangian-L0/r0/summary.json");
  EXPECT_EQ(labels.status, "unstable");
  EXPECT_LT(labels.time, 0.5);
  EXPECT_TRUE(labels.metrics.count("velocity_error_l2")) << "an expected stop keeps its metrics";
  std::ifstream csv(dir / "bench.csv");
  std::string header, line, all;
  std::getline(csv, header);
  for (const char* column : {",time_s,", ",expect,", ",measured,", ",status,"})
    EXPECT_NE(header.find(column), std::string::npos) << header;
  while (std::getline(csv, line)) all += line + "\n";
  EXPECT_NE(all.find("lagrangian,0,"), std::string::npos) << all;
  EXPECT_NE(all.find(",unstable,unstable,1,"), std::string::npos) << all;
}

// The same stop where the scene does not expect it is a failed run: bench exits 2; a wrong value
// of the key is bad input naming it.
TEST(Cli, BenchFailsOnAnUnexpectedUnstableStop) {
  const auto dir = fresh("bench_unexpected");
  const Result r = parallax("bench " + scene("taylor-green-2d") +
                            " --solvers lagrangian --levels 0 --repeat 1 --no-figures "
                            "--set solvers.lagrangian.expect=ok --out " +
                            dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output.find("unstable (expected)"), std::string::npos) << r.output;
  for (const auto& line : table_lines(r.output)) EXPECT_LE(line.size(), 120u) << line;
  const Result bad = parallax("bench " + scene("taylor-green-2d") +
                              " --solvers lagrangian --levels 0 --repeat 1 --no-figures "
                              "--set solvers.lagrangian.expect=sometimes --out " +
                              dir.string());
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("solvers.lagrangian.expect"), std::string::npos) << bad.output;
}

// Gerstner's wave in three solvers gives more error columns than 120 characters hold: the table
// goes on in a second block and abbreviates long names with a legend, every line within 120.
TEST(Cli, BenchTableFitsIn120Columns) {
  const auto dir = fresh("bench_width");
  const Result r =
      parallax("bench " + scene("gerstner-deep-compare") +
               " --levels 0 --repeat 1 --no-figures --set time.periods=0.5 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto lines = table_lines(r.output);
  ASSERT_GT(lines.size(), 5u) << r.output;
  for (const auto& line : lines) EXPECT_LE(line.size(), 120u) << line;
  EXPECT_NE(r.output.find("u L2 = velocity_error_l2"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("_native"), std::string::npos) << "solvers' own estimators stay out";
  EXPECT_NE(r.output.find("best for cost: "), std::string::npos) << r.output;
}

// A report judges or fails: one asked to read saved runs that are not there exits 2 and names them,
// and so does one whose --from directory does not exist.
TEST(Cli, ReportFromMissingRunsFails) {
  const Result none =
      parallax("report --from /nonexistent/parallax --scenes taylor-green-2d --out " +
               fresh("report_none").string());
  EXPECT_EQ(none.code, 2) << none.output;
  EXPECT_NE(none.output.find("/nonexistent/parallax"), std::string::npos) << none.output;
  const auto empty = fresh("report_empty_from");
  std::filesystem::create_directories(empty);
  const Result r = parallax("report --from " + empty.string() + " --scenes taylor-green-2d --out " +
                            fresh("report_empty").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("MISSING run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("eulerian-L0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("0 checks passed, 0 failed"), std::string::npos) << r.output;
}

// Saved runs whose summary lacks a checked metric: the check fails, the report exits 2, and the
// page shows the kinds apart and the solver x solver matrix of the cross checks.
TEST(Cli, ReportFailsAMissingMetricAndShowsKindsAndCrossMatrix) {
  const auto from = fresh("report_saved");
  const auto out = fresh("report_saved_out");
  const std::string file = scene("poiseuille-2d");
  for (const char* solver : {"exact", "eulerian", "sph"}) {
    const int levels = std::string(solver) == "eulerian" ? 3 : 1;
    for (int level = 0; level < levels; ++level) {
      const auto dir = from / "runs" / "poiseuille-2d" / fmt::format("{}-L{}", solver, level);
      const Result run = parallax(fmt::format(
          "run {} --solver {} --level {} -q --no-fields --sample-grid 16 --set time.end=0.05 "
          "--out {}",
          file, solver, level, dir.string()));
      ASSERT_EQ(run.code, 0) << run.output;
    }
  }
  const Result ok = parallax("report --quick --from " + from.string() +
                             " --scenes poiseuille-2d --out " + out.string());
  EXPECT_NE(ok.output.find("cross checks:"), std::string::npos) << ok.output;
  std::ifstream page(out / "index.html");
  std::stringstream html;
  html << page.rdbuf();
  EXPECT_NE(html.str().find("Cross checks: solver against solver"), std::string::npos);
  EXPECT_NE(html.str().find("Residual checks"), std::string::npos);
  EXPECT_NE(html.str().find("<th>against eulerian</th>"), std::string::npos);
  // Drop the metric a check reads from one saved summary: that check now fails.
  const auto summary = from / "runs" / "poiseuille-2d" / "sph-L0" / "summary.json";
  Summary s = read_summary(summary);
  ASSERT_EQ(s.metrics.erase("velocity_error_l2"), 1u);
  write_summary(summary, s);
  const Result missing = parallax("report --quick --from " + from.string() +
                                  " --scenes poiseuille-2d --out " + out.string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("sph level 0 reports no velocity_error_l2"), std::string::npos)
      << missing.output;
}

}  // namespace
}  // namespace parallax
