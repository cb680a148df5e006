#pragma once
// parallax bench: every solver that supports a scene, over its ladder of levels, each run repeated
// and timed in its own process (so that peak memory is the run's own); medians, the error of every
// metric, the pairwise differences between solvers on a common probe grid, a table, bench.csv and
// figures.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/summary.h"

namespace parallax {

struct BenchOptions {
  std::vector<std::string> solvers;  // empty: every solver that supports the scene
  std::vector<int> levels;           // empty: every level (quick: the quick levels)
  int repeat = 3;
  bool quick = false;
  bool figures = true;
  std::filesystem::path out = "bench";
  std::vector<std::string> overrides;  // --set, applied to every scene
  int sample_grid = 16;
  int ranks = 1;  // MPI ranks for each run of a solver that can spread one (Solver::distributed)
};

struct BenchRow {
  std::string scene, solver;
  int level = 0;
  Summary summary;                            // of the first repeat
  std::vector<double> walls;                  // every repeat's wall seconds
  std::vector<double> memories;               // every repeat's peak memory (MB)
  std::map<std::string, double> differences;  // relative L2 against other solvers at the end time
  std::filesystem::path dir;                  // the first repeat's run directory
  double wall_median() const;
  double wall_spread() const;  // (max - min) / median
  double memory_median() const;
};

// The metrics of a row that measure an error (its `errors` and every metric named *error* or
// *deviation*), for the error-against-cost figure.
std::map<std::string, double> error_metrics(const Summary& summary);

// Runs the benchmark; returns the exit code (0 when every run ended ok, 2 otherwise).
int run_bench(const std::vector<std::string>& scene_files, const BenchOptions& options);

void write_bench_csv(const std::filesystem::path& file, const std::vector<BenchRow>& rows);
std::string bench_table(const std::vector<BenchRow>& rows);

}  // namespace parallax
