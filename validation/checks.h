#pragma once
// Running a scene's levels and judging its checks (the `checks:` list of a scene file): shared by
// the validation tests, `parallax bench` and `parallax report`.
//
// A verdict can go either way. A check names its solvers and levels; when the caller set out to run
// them (its plan covers them) the check fails if any of those runs is missing, ended otherwise than
// the scene expects (`solvers.<name>.expect`), or reports the metric as absent, NaN or Inf. Checks
// outside the plan (say, finest-level checks in a quick report) are shown as not run.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/summary.h"

namespace parallax {

struct LevelRun {
  int level = 0;
  Summary summary;
  std::filesystem::path dir;
};

// Solver -> the levels a caller set out to run.
using RunPlan = std::map<std::string, std::vector<int>>;
using SceneRuns = std::map<std::string, std::vector<LevelRun>>;

// The sample grid (n x n cell centres of the box) on which every run of the validation layer
// records its velocity at the output times (samples.csv), the common ground of cross checks.
inline constexpr int cross_sample_grid = 16;

// Runs `solver` on `scene` at each of `levels` (all of the solver's levels when empty), quietly,
// into out_root/<solver>-L<level>, with samples.csv on the cross-check grid. Field output is
// skipped unless `fields`.
std::vector<LevelRun> run_levels(const Scene& scene, const std::string& solver,
                                 const std::vector<int>& levels,
                                 const std::filesystem::path& out_root, bool fields = false);

struct CheckOutcome {
  Check check;
  std::string solver;
  bool in_plan = false;  // the caller set out to run what it needs (else: not run)
  bool passed = false;
  bool broken = false;  // a run missing, ended otherwise than expected, or the metric absent/NaN
  double value = NAN;   // the metric (worst over the levels checked) or the observed order
  std::string detail;   // "velocity_error_l2 = 1.2e-3 <= 2e-3 at level 2"

  // A miss of an open target (Check::open) or of a benchmark's bound is shown but does not fail;
  // a missing, NaN or Inf metric fails whatever the check's kind.
  enum class Verdict { pass, fail, missed_open, missed_benchmark, not_run };
  Verdict verdict() const;
  // "pass", "FAIL", "MISSED (open target)", "MISSED (benchmark)" or "not run".
  const char* verdict_text() const;
  bool counts_as_validation() const {
    return check.kind == CheckKind::reference || check.kind == CheckKind::cross;
  }
};

// Observed convergence order of `metric` over the runs: the least-squares slope of log metric
// against log h, or against log dt when the levels share h and differ in their fixed dt (a time
// study). NaN with fewer than two usable runs.
double observed_order(const Scene& scene, const std::string& solver,
                      const std::vector<LevelRun>& runs, const std::string& metric);

// The record a field cross metric compares: samples.csv (velocity_difference_l2), wake.csv
// (wake_velocity_difference_l2), spectrum.csv (spectrum_error, spectrum_departure_wavenumber) or
// spectrum_t<T>.csv (the same with the suffix _t<T>); empty for a scalar metric.
std::string sample_file(const std::string& metric);

// The RMS difference of two runs' sampled velocity (points where both have fluid), in units of
// the scene's coefficient velocity (an inflow's mean speed, else its velocity scale):
//   velocity_difference_l2: on the common grid, the largest over the output times both sampled;
//   wake_velocity_difference_l2: on the wake line behind the measured body, at the last output
//     time both sampled.
// NaN when either record is missing or they share no time.
double velocity_difference_l2(const Scene& scene, const std::filesystem::path& a,
                              const std::filesystem::path& b,
                              const std::string& metric = "velocity_difference_l2");

// Judges every check whose solvers `plan` names; `runs` holds what was run (or read).
std::vector<CheckOutcome> judge_checks(const Scene& scene, const SceneRuns& runs,
                                       const RunPlan& plan);

// The bound of a check as text: "<= 0.02", "in [5.57, 5.59]", ">= 1.9 (order)".
std::string bound_text(const Check& check);

// The expected end of a solver's runs on a scene: its block's `expect` ("ok" by default).
std::string expected_status(const Scene& scene, const std::string& solver);

}  // namespace parallax
