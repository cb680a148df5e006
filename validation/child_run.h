#pragma once
// One `parallax run` in a child process of this very binary: its peak memory is its own, and a
// crash in one run does not take a benchmark or a report down. The run's output goes to <dir>.log.
#include <filesystem>
#include <string>
#include <vector>

#include "core/summary.h"

namespace parallax {

struct ChildRun {
  std::string scene_file, solver;
  int level = 0;
  std::filesystem::path dir;
  std::vector<std::string> overrides;
  std::vector<std::string> extra;  // further `parallax run` arguments, e.g. "--sample-grid 16"
  int ranks = 1;                   // more than one: started through mpirun
  double time_limit = 0.0;         // wall seconds after which timeout(1) stops it (0: none)
};

// The summary the child wrote, or a "failed" summary saying where its log is. `exit_code`, when
// given, receives the child's exit code (124 when it ran past its time limit, 128 + N when a
// signal N ended it).
Summary run_child(const ChildRun& run, int* exit_code = nullptr);
std::string run_command(const ChildRun& run);  // the command line, as a user would type it
// "env -u ... mpirun -n N --oversubscribe [--allow-run-as-root] ": the start of a command that runs
// on N ranks from this process. An MPI singleton's OpenMPI and PMIx variables would make a nested
// mpirun attach to it and exit without starting anything, so the prefix removes them; as root
// OpenMPI asks for --allow-run-as-root.
std::string mpirun_prefix(int ranks);
// A word for /bin/sh: unchanged when it holds only safe characters, else single-quoted.
std::string shell_quote(const std::string& word);

}  // namespace parallax
