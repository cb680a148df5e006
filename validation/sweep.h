#pragma once
// parallax sweep: one scene, one solver, run over the product of the values of one or two keys
// (core/sweep_spec.h), each point a `parallax run` of its own (child_run.h) judged by how it
// ended. Writes <out>/sweep.csv (per point: the values, status, reason, time reached, steps, wall
// time, the solver's bound, every metric and error), <out>/sweep.json (what was swept, so that the
// same command continues an interrupted sweep) and figures (validation/scripts/sweep_figures.py):
// the stability map for two keys, error against cost with its Pareto front, each metric against
// the value for one key.
//
// A point ends `ok`, `unstable` with the solver's reason, or `refused` with the reason the run
// was refused (a value the scene rejects, a step above the bound without beyond_bounds). Anything
// else is a failure of the sweep: a crash, no summary, a run past its time limit, an unstable or
// failed run without a reason, or a NaN or Inf in a field file it wrote. (A NaN metric, one that
// could not be computed, is named in the reason of an ok point.)
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/solver.h"
#include "core/sweep_spec.h"

namespace parallax {

struct SweepOptions {
  std::string scene_file;
  SweepSpec spec;
  int repeat = 1;  // runs per point: the wall time is their median
  std::filesystem::path out = "sweep";
  bool fresh = false;  // discard the points of an earlier sweep in `out`
  bool figures = true;
  bool progress = true;  // a line per point
};

struct SweepPoint {
  int index = 0;
  std::vector<std::string> values;  // one per axis
  std::string status;               // ok, unstable, refused, failed (a failure of the sweep)
  std::string reason;
  double time = NAN, end_time = NAN, wall_seconds = NAN;
  long steps = 0;
  int runs = 0;
  double dt_bound = NAN;      // the smallest of the solver's bounds at this point (s)
  std::string bound;          // its name and formula
  Metrics bounds;             // every bound's step by name (s)
  bool within_bounds = true;  // the run would be taken without beyond_bounds
  // The step a fixed dt is checked against: the solver's stable step at the start (its bounds
  // times the level's cfl, and whatever the solver adds, e.g. the label grid's distortion); NaN
  // when the level's step is adaptive or the solver could not start.
  double stable_dt = NAN;
  Metrics metrics, errors;
};

struct SweepResult {
  std::vector<SweepPoint> points;
  int failures() const;
};

// Runs the points not finished in an earlier invocation into the same `out` (refuses an `out`
// that holds a different sweep unless `fresh`), writes sweep.csv after each point and the figures
// at the end. InputError for a scene, key or value that cannot be swept at all.
SweepResult run_sweep(const SweepOptions& options);

// The points recorded in a sweep directory (points/*/point.json), in order.
std::vector<SweepPoint> read_sweep_points(const std::filesystem::path& out);

// Along the first axis, for each value of the second (one row when there is one axis): the
// largest value up to which every point ended ok, the first that did not, and the largest the
// solver takes without beyond_bounds (its own bound in the key's units).
struct SweepEdge {
  std::string row;  // the second axis' value ("" with one axis)
  std::optional<double> last_ok, first_not_ok, last_within_bounds, first_beyond_bounds;
  // At the last ok point: its largest step over the solver's stable step (step_over_bound_max),
  // the measured edge in the solver's own units.
  std::optional<double> last_ok_step_over_bound;
};
std::vector<SweepEdge> sweep_edges(const SweepSpec& spec, const std::vector<SweepPoint>& points);

// The first non-finite value in the field files of a run directory ("fields/000003.h5:/u[17] =
// nan"), or "" when every value is finite.
std::string first_nonfinite_field(const std::filesystem::path& run_dir);

}  // namespace parallax
