// The parallax command as a user meets it: help, exit codes (0 ok, 1 bad input, 2 run failed or
// unstable), one-line error messages, interruption by a signal and restart.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/summary.h"
#include "validation/child_run.h"

namespace parallax {
namespace {

struct Result {
  int code = -1;
  std::string output;
};

Result shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Result parallax(const std::string& args) {
  return shell(std::string(PARALLAX_BINARY) + " " + args);
}

std::string scene(const std::string& name) {
  return std::string(PARALLAX_SOURCE_DIR) + "/validation/cases/" + name + ".yaml";
}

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
  EXPECT_EQ(s.status, "failed");
  EXPECT_NE(s.message.find("interrupted by signal 15"), std::string::npos) << s.message;
  EXPECT_GT(s.steps, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.h5"));
  // The restart continues from the checkpoint; stop it again right away to keep the test short.
  const Result again = parallax("run --restart " + dir.string() + " --quiet --stop-after-steps " +
                                std::to_string(s.steps + 5));
  EXPECT_EQ(again.code, 2);
  const Summary t = read_summary(dir / "summary.json");
  EXPECT_EQ(t.steps, s.steps + 5);
  EXPECT_NE(t.message.find("stopped after step"), std::string::npos);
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

}  // namespace
}  // namespace parallax
