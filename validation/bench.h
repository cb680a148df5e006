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
  std::string expect = "ok";                  // the scene's `solvers.<name>.expect`
  Summary summary;                            // of the first repeat
  std::vector<double> walls;                  // every repeat's wall seconds
  std::vector<double> memories;               // every repeat's peak memory (MB)
  std::map<std::string, double> differences;  // relative L2 against other solvers at the end time
  std::filesystem::path dir;                  // the first repeat's run directory
  double wall_median() const;
  double wall_spread() const;  // (max - min) / median
  double memory_median() const;
  // A measured result: the run ended ok, or stopped unstable where the scene expects it, on a
  // state the run measured (a solver's own bound; its metrics are those of the time it reached).
  bool measured() const;
  // What makes bench exit 2: a failed run (crash, failed solve, status failed), one stopped by
  // the run loop's guard (NaN, Inf, energy growth: nothing measured), or one that stopped unstable
  // where the scene does not expect it.
  bool failed() const;
  std::string status_text() const;  // "ok", "unstable (expected)", "unstable", "failed"
};

// Each solver's finest measured run among `rows`, in the order the solvers first appear.
std::vector<const BenchRow*> finest_measured(const std::vector<BenchRow>& rows);

// The metrics of a row that measure an error (its `errors` and every metric named *error* or
// *deviation*), for the error-against-cost figure.
std::map<std::string, double> error_metrics(const Summary& summary);
// The error metrics that compare solvers: error_metrics without the solvers' own estimators
// (`*_native`), which the table, the ranking and the error-against-cost figure leave out.
std::map<std::string, double> shared_error_metrics(const Summary& summary);

// Runs the benchmark; returns the exit code: 0 when every run is a measured result (ended ok, or
// stopped unstable as the scene expects), 2 when any failed (BenchRow::failed).
int run_bench(const std::vector<std::string>& scene_files, const BenchOptions& options);

// A CSV cell: quoted when it holds a comma, a quote or a newline (newlines become spaces).
std::string csv_cell(std::string s);
void write_bench_csv(const std::filesystem::path& file, const std::vector<BenchRow>& rows);
// The table bench prints, at most 120 columns wide: per scene the runs (solver, level, resolution,
// wall median and spread, status, time reached, the shared error metrics in %; long names
// abbreviated with a legend), the L2 differences between the solvers' finest runs, and one closing
// line naming the solver with the best error for its cost (bench_ranking).
std::string bench_table(const std::vector<BenchRow>& rows);
// The closing line of a scene's table. The main error metric is the first of velocity_error_l2,
// surface_elevation_error, phase_speed_error, position_error_max, kinetic_energy_decay_error,
// front_position_error_max, ghia_max_deviation (else the first in name order) that every ranked
// solver reports; ranked are the solvers other than `exact` (the reference) with runs that reached
// the end time. The best is the one whose error against median wall time, log-log interpolated
// between its levels, is lowest at the geometric middle of the wall-time range every ranked solver
// covers; when those ranges do not overlap, the one with the smallest product error x wall time
// over its levels. The line states which definition it used.
std::string bench_ranking(const std::vector<BenchRow>& scene_rows);

}  // namespace parallax
