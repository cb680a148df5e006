#pragma once
// The run loop: drives one solver over one scene from t = 0 (or a checkpoint) to the end time, with
// field output, monitors, checkpoints and the stability guard on their schedules, and writes
// summary.json. Everything a run writes lives in one directory (README, "Outputs").
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/monitor.h"
#include "core/scene.h"
#include "core/solver.h"
#include "core/summary.h"

namespace parallax {

// Metrics computed from the whole run (time series of monitor.csv, reference data) beside the
// solver's own; the validation layer provides them.
using RunMetrics = std::function<Metrics(const Scene&, const Solver&, const MonitorLog&)>;

struct RunOptions {
  int level = 0;
  std::filesystem::path out_dir;
  bool restart = false;                  // continue from out_dir/checkpoint.h5
  std::optional<long> stop_after_steps;  // stop as if interrupted after this many steps (tests)
  bool progress = true;                  // the progress line (rank 0, stderr)
  bool header = true;                    // the run header (groups, terms, bounds)
  bool write_fields = true;
  // A fresh run into a directory that already holds a run (summary.json or checkpoint.h5): refuse
  // with an InputError naming it (the command line without --force), or replace it, its files
  // removed once the new run is known to start (library callers, tests, --force).
  bool replace_existing = true;
  RunMetrics run_metrics;
  // Called at every output time (t = 0, each output interval, the end), fields written or not:
  // bench samples every solver on one probe grid at the same times through it.
  std::function<void(const Solver&, double t)> on_output;
  // Called when the run reaches each of these times (increasing), which the steps land on
  // exactly; a restart calls it only for the times after its checkpoint.
  std::vector<double> snapshot_times;
  std::function<void(const Solver&, double t)> on_snapshot;
};

struct RunResult {
  Summary summary;
  int exit_code = 0;  // 0 ok or stopped as asked, 2 failed, unstable or interrupted
  std::filesystem::path dir;
};

// The default output directory: runs/<scene>/<solver>-L<level>.
std::filesystem::path default_run_dir(const Scene& scene, const std::string& solver, int level);

// Runs the scene; InputError (nothing written) when check_startable or check_fixed_dt refuses it.
RunResult run(const Scene& scene, Solver& solver, const RunOptions& options);

// What a run checks before it creates anything. check_startable: the solver supports the scene,
// the level exists and the solver accepts it (Solver::accepts). check_fixed_dt, on a solver
// started at the level: a fixed time step (the level's dt, else time.dt) is within the solver's
// stable step. Each throws InputError with the message `parallax run` exits with.
void check_startable(const Scene& scene, const Solver& solver, int level);
void check_fixed_dt(const Scene& scene, const Solver& solver, const Resolution& level);

// The message `parallax run` would refuse the level with, or nothing when it would step: the same
// two checks, the solver started (which may itself refuse) only when the level has a fixed step.
// `stable_dt`, when given, receives the started solver's stable step, the one a fixed step is
// checked against (NaN when the solver was not started).
std::optional<std::string> run_refusal(const Scene& scene, Solver& solver, int level,
                                       double* stable_dt = nullptr);

// Reads the scene text, solver name and level stored in a run directory's checkpoint, so that
// `parallax run --restart DIR` can rebuild them. `overrides` apply to the stored scene.
struct RestartInfo {
  std::string scene_text, scene_file, solver;
  int level = 0;
};
RestartInfo read_restart_info(const std::filesystem::path& dir);

// Installs SIGINT/SIGTERM handlers that make the run loop stop after the current step, writing a
// checkpoint and a summary (status "interrupted": "interrupted by signal ...", exit code 2).
void install_signal_handlers();

}  // namespace parallax
