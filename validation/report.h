#pragma once
// parallax report: runs the validation scenes (validation/cases/*.yaml) at their levels, judges
// each scene's checks, and writes report/index.html (per scene: what it checks and its source,
// metrics against reference and tolerance with pass/fail, observed convergence orders, the
// error-against-cost and time-series figures, the commands that regenerate every number) and
// report/summary.md. Every number comes from a run made by this invocation, or from the saved runs
// of --from DIR.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/scene.h"
#include "validation/checks.h"
#include "validation/sweep.h"

namespace parallax {

struct ReportOptions {
  bool quick = false;  // each solver's quick levels only (CI-sized)
  std::filesystem::path out = "report";
  std::filesystem::path from;        // read saved runs instead of running
  std::vector<std::string> scenes;   // scene names or files; empty: every validation scene
  std::vector<std::string> solvers;  // empty: every solver a scene's checks name
  bool figures = true;
};

// A run's final spectrum against the scene's reference run (the finest spectral level).
struct SpectrumRow {
  std::string solver;
  int level = 0;
  double wall_seconds = NAN;
  double spectrum_error = NAN;  // validation/spectrum.h compare_spectra
  double departure = NAN;       // spectrum_departure_wavenumber
};

// One of a scene's sweeps (`sweeps:`), run by the full report only.
struct SweepReport {
  SweepSpec spec;
  bool run = false;  // false in a quick report: shown as not run
  std::filesystem::path dir;
  std::vector<SweepPoint> points;
  std::vector<SweepEdge> edges;
  std::vector<std::string> figures;  // file names inside the report folder
  std::string command;
  int failures() const;
};

struct SceneReport {
  Scene scene;
  std::string file;
  RunPlan plan;  // what this report set out to run (or read) per solver
  SceneRuns runs;
  std::vector<std::string> missing;  // runs asked for with no summary (their directories)
  std::vector<CheckOutcome> outcomes;
  std::map<std::string, std::map<std::string, double>> orders;  // solver -> metric -> order
  std::vector<std::string> commands;
  std::vector<std::string> figures;  // file names inside the report folder
  std::string spectrum_reference;    // "spectral L2": what `spectra` compares with
  std::vector<SpectrumRow> spectra;
  std::vector<SweepReport> sweeps;
  int count(CheckOutcome::Verdict v) const;
  int count(CheckOutcome::Verdict v, CheckKind kind) const;
  // Judged (in the plan) checks of the validation kinds (reference and cross) with verdict v.
  int validation(CheckOutcome::Verdict v) const;
  int judged() const;  // checks in the plan, of every kind
  int passed() const { return count(CheckOutcome::Verdict::pass); }
  int failed() const { return count(CheckOutcome::Verdict::fail); }
  int missed_open() const { return count(CheckOutcome::Verdict::missed_open); }
  int skipped() const { return count(CheckOutcome::Verdict::not_run); }
};

// Returns the exit code: 0 when every check in the plan passed (or missed an open or benchmark
// target), 2 when one failed, when no check was judged, or when a run it was to read is missing.
int run_report(const ReportOptions& options);

void write_report_html(const std::filesystem::path& file, const std::vector<SceneReport>& scenes,
                       const ReportOptions& options);
void write_report_markdown(const std::filesystem::path& file,
                           const std::vector<SceneReport>& scenes, const ReportOptions& options);

}  // namespace parallax
