#include "validation/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "core/errors.h"
#include "core/scales.h"
#include "validation/bench.h"
#include "validation/child_run.h"
#include "validation/figures.h"
#include "validation/reference_data.h"
#include "validation/registry.h"
#include "validation/spectrum.h"

namespace parallax {

namespace {

std::filesystem::path cases_dir() {
  return std::filesystem::path(PARALLAX_SOURCE_DIR) / "validation" / "cases";
}

std::vector<std::string> scene_files(const ReportOptions& o) {
  std::vector<std::string> files;
  if (o.scenes.empty()) {
    for (const auto& e : std::filesystem::directory_iterator(cases_dir())) {
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    }
  }
  for (const auto& s : o.scenes) {
    const auto named = cases_dir() / (s + ".yaml");
    files.push_back(std::filesystem::exists(named) ? named.string() : s);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The solvers a scene's checks concern, in registry order.
std::vector<std::string> checked_solvers(const Scene& scene, const ReportOptions& o) {
  std::set<std::string> named;
  for (const auto& c : scene.checks) {
    named.insert(c.solvers.begin(), c.solvers.end());
    if (!c.against.empty()) named.insert(c.against);
  }
  std::vector<std::string> out;
  for (const auto& name : solver_names()) {
    if (!o.solvers.empty() &&
        std::find(o.solvers.begin(), o.solvers.end(), name) == o.solvers.end()) {
      continue;
    }
    const SolverBlock* block = scene.solver(name);
    const bool has_levels = block && !block->levels.empty();
    if (has_levels && named.count(name)) out.push_back(name);
  }
  return out;
}

std::vector<int> report_levels(const Scene& scene, const std::string& solver, bool quick) {
  const SolverBlock* block = scene.solver(solver);
  const int n = quick ? block->quick_levels : static_cast<int>(block->levels.size());
  std::vector<int> out;
  for (int i = 0; i < n; ++i) out.push_back(i);
  return out;
}

void observe_orders(SceneReport& r) {
  for (const auto& [solver, runs] : r.runs) {
    if (runs.size() < 2) continue;
    std::set<std::string> metrics;
    for (const auto& run : runs) {
      for (const auto& [k, v] : error_metrics(run.summary)) {
        if (r.scene.reference.values.count(k) == 0 && run.summary.metrics.count(k))
          metrics.insert(k);
      }
    }
    for (const auto& m : metrics) {
      const double order = observed_order(r.scene, solver, runs, m);
      if (std::isfinite(order)) r.orders[solver][m] = order;
    }
  }
}

// The final spectra of the runs that wrote one (monitor.spectrum), over the finest run of the
// scene's reference solver (the spectral one, else none) with their ratios to it; each run's
// spectrum_error and departure wavenumber against it, against its wall time (<scene>_spectra.csv
// and the figure's third panel). The spectra at the scene's monitor.spectrum_times in one figure
// each (<scene>_spectra_t<T>.png).
void draw_spectra_figure(SceneReport& r, const ReportOptions& o) {
  std::vector<std::string> files = {"spectrum.csv"};
  for (double t : r.scene.monitor.spectrum_times) files.push_back(spectrum_file(t));
  for (std::size_t f = 0; f < files.size(); ++f) {
    const bool final_state = f == 0;
    std::vector<std::string> dirs;
    const LevelRun* reference = nullptr;
    for (const auto& [solver, runs] : r.runs) {
      for (const auto& run : runs) {
        if (!std::filesystem::exists(run.dir / files[f])) continue;
        dirs.push_back(run.dir.string());
        if (solver == "spectral" && (!reference || run.level > reference->level)) reference = &run;
      }
    }
    if (dirs.empty()) continue;
    const std::string name =
        r.scene.name + "_spectra" +
        (final_state ? std::string()
                     : fmt::format("_t{:g}", r.scene.monitor.spectrum_times[f - 1])) +
        ".png";
    std::vector<std::string> args = {(o.out / name).string(), "--file", files[f]};
    if (reference && final_state) {
      r.spectrum_reference = fmt::format("spectral L{}", reference->level);
      const auto csv = o.out / (r.scene.name + "_spectra.csv");
      std::ofstream out(csv);
      out << "solver,level,wall_seconds,spectrum_error,spectrum_departure_wavenumber\n";
      for (const auto& [solver, runs] : r.runs) {
        for (const auto& run : runs) {
          if (&run == reference || !std::filesystem::exists(run.dir / "spectrum.csv")) continue;
          SpectrumRow row{solver, run.level, run.summary.wall_seconds};
          const double h = run.summary.resolution.h, href = reference->summary.resolution.h;
          row.spectrum_error = compare_spectra("spectrum_error", run.dir, h, reference->dir, href);
          row.departure =
              compare_spectra("spectrum_departure_wavenumber", run.dir, h, reference->dir, href);
          out << fmt::format("{},{},{},{},{}\n", solver, run.level, row.wall_seconds,
                             row.spectrum_error, row.departure);
          r.spectra.push_back(row);
        }
      }
      args.insert(args.end(), {"--reference", reference->dir.string(), "--cost", csv.string()});
    } else if (reference) {
      args.insert(args.end(), {"--reference", reference->dir.string()});
    }
    if (!o.figures) continue;
    args.insert(args.end(), dirs.begin(), dirs.end());
    if (draw_figures("spectra_figure.py", args) && std::filesystem::exists(o.out / name)) {
      r.figures.push_back(name);
    }
  }
}

// The 3D Taylor–Green vortex: every run's -dE/dt over the DNS's, the scheme's own share of the
// decay, and the peak's error against wall time (<scene>_dissipation.png).
void draw_dissipation_figure(SceneReport& r, const ReportOptions& o) {
  if (!r.scene.initial_as<TaylorGreen3DState>() || !o.figures) return;
  const double mass = fluid_volume(r.scene) * r.scene.fluid.density;
  std::vector<std::string> args = {(o.out / (r.scene.name + "_dissipation.png")).string(),
                                   (reference_dir() / "tgv_re1600_spectral512.csv").string(),
                                   fmt::format("{:.17g}", mass),
                                   fmt::format("{:.17g}", r.scene.fluid.viscosity.value_or(0.0))};
  const std::size_t fixed = args.size();
  for (const auto& [solver, runs] : r.runs) {
    for (const auto& run : runs) {
      if (std::filesystem::exists(run.dir / "monitor.csv")) args.push_back(run.dir.string());
    }
  }
  const std::string name = r.scene.name + "_dissipation.png";
  if (args.size() > fixed && draw_figures("dissipation_figure.py", args) &&
      std::filesystem::exists(o.out / name)) {
    r.figures.push_back(name);
  }
}

// A standing wave's amplitude histories over Prosperetti's.
void draw_standing_wave_figure(SceneReport& r, const ReportOptions& o) {
  if (!r.scene.initial_as<StandingWaveState>() || !o.figures) return;
  const std::string name = r.scene.name + "_amplitude.png";
  std::vector<std::string> args = {(o.out / name).string()};
  for (const auto& [solver, runs] : r.runs) {
    for (const auto& run : runs) {
      if (std::filesystem::exists(run.dir / "monitor.csv")) args.push_back(run.dir.string());
    }
  }
  if (args.size() > 1 && draw_figures("standing_wave_figure.py", args) &&
      std::filesystem::exists(o.out / name)) {
    r.figures.push_back(name);
  }
}

// The report's runs as bench rows (one repeat each), so that bench's figure script draws them.
void draw_scene_figures(SceneReport& r, const ReportOptions& o) {
  std::vector<BenchRow> rows;
  for (const auto& [solver, runs] : r.runs) {
    for (const auto& run : runs) {
      BenchRow row;
      row.scene = r.scene.name, row.solver = solver, row.level = run.level,
      row.summary = run.summary;
      row.expect = expected_status(r.scene, solver);
      row.walls = {run.summary.wall_seconds};
      row.memories = {run.summary.peak_memory_mb};
      row.dir = run.dir;
      rows.push_back(row);
    }
  }
  const auto csv = o.out / (r.scene.name + "_runs.csv");
  write_bench_csv(csv, rows);
  if (o.figures && draw_figures("bench_figures.py", {csv.string(), o.out.string()})) {
    for (const char* kind : {"_error_vs_cost.png", "_series.png"}) {
      if (std::filesystem::exists(o.out / (r.scene.name + kind)))
        r.figures.push_back(r.scene.name + kind);
    }
  }
  draw_spectra_figure(r, o);
  draw_dissipation_figure(r, o);
  draw_standing_wave_figure(r, o);
}

// The scene's sweeps, in a full report: run (or read with --from) into sweeps/<scene>/<name>, their
// figures copied beside the page as <scene>_<name>_<figure>.png.
void report_sweeps(SceneReport& r, const ReportOptions& o) {
  for (const auto& spec : r.scene.sweeps) {
    if (!o.solvers.empty() &&
        std::find(o.solvers.begin(), o.solvers.end(), spec.solver) == o.solvers.end()) {
      continue;
    }
    SweepReport w;
    w.spec = spec;
    w.dir = (o.from.empty() ? o.out : o.from) / "sweeps" / r.scene.name / spec.name;
    std::string command =
        fmt::format("parallax sweep {} --solver {} --level {}", r.file, spec.solver, spec.level);
    for (const auto& a : spec.axes) {
      command +=
          " --vary " + shell_quote(a.key + "=" + fmt::format("{}", fmt::join(a.values, ",")));
    }
    for (const auto& s : spec.set) command += " --set " + shell_quote(s);
    if (spec.beyond_bounds) command += " --beyond-bounds";
    w.command = command + " --out " + shell_quote(w.dir.string());
    if (!o.quick) {
      w.run = true;
      if (o.from.empty()) {
        fmt::print("{}: sweep {} ({}) ...\n", r.scene.name, spec.name, spec.solver);
        std::fflush(stdout);
        SweepOptions so;
        so.scene_file = r.file;
        so.spec = spec;
        so.out = w.dir;
        so.fresh = true;
        so.figures = o.figures;
        w.points = run_sweep(so).points;
      } else {
        w.points = read_sweep_points(w.dir);
        if (w.points.empty()) r.missing.push_back(w.dir.string());
      }
      w.edges = sweep_edges(spec, w.points);
      for (const char* f : {"stability_map.png", "error_vs_cost.png", "metrics.png"}) {
        if (!std::filesystem::exists(w.dir / f)) continue;
        const std::string name = fmt::format("{}_{}_{}", r.scene.name, spec.name, f);
        std::filesystem::copy_file(w.dir / f, o.out / name,
                                   std::filesystem::copy_options::overwrite_existing);
        w.figures.push_back(name);
      }
    }
    r.sweeps.push_back(w);
  }
}

SceneReport report_scene(const std::string& file, const ReportOptions& o) {
  SceneReport r{load_scene_file(file), file};
  const auto runs_root = (o.from.empty() ? o.out / "runs" : o.from / "runs") / r.scene.name;
  for (const auto& solver : checked_solvers(r.scene, o)) {
    r.plan[solver];  // a solver with no level in a quick report: its checks are shown as not run
    for (int level : report_levels(r.scene, solver, o.quick)) {
      ChildRun child{file,  solver,
                     level, runs_root / fmt::format("{}-L{}", solver, level),
                     {},    {"--no-fields", fmt::format("--sample-grid {}", cross_sample_grid)}};
      r.plan[solver].push_back(level);
      r.commands.push_back(run_command(child));
      Summary s;
      if (o.from.empty()) {
        fmt::print("{}: {} level {} ...\n", r.scene.name, solver, level);
        std::fflush(stdout);
        s = run_child(child);
      } else if (std::filesystem::exists(child.dir / "summary.json")) {
        s = read_summary(child.dir / "summary.json");
      } else {
        r.missing.push_back(child.dir.string());
        continue;
      }
      if (s.status != "ok") {
        const bool expected = s.status == expected_status(r.scene, solver);
        fmt::print("  {}{}: {}\n", s.status, expected ? " (as the scene expects)" : "", s.message);
      }
      r.runs[solver].push_back({level, s, child.dir});
    }
  }
  r.outcomes = judge_checks(r.scene, r.runs, r.plan);
  observe_orders(r);
  draw_scene_figures(r, o);
  report_sweeps(r, o);
  return r;
}

}  // namespace

int SweepReport::failures() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(),
                                        [](const SweepPoint& p) { return p.status == "failed"; }));
}

int SceneReport::count(CheckOutcome::Verdict v) const {
  return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(),
                                        [v](const auto& c) { return c.verdict() == v; }));
}

int SceneReport::count(CheckOutcome::Verdict v, CheckKind kind) const {
  return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(), [&](const auto& c) {
    return c.verdict() == v && c.check.kind == kind;
  }));
}

int SceneReport::validation(CheckOutcome::Verdict v) const {
  return count(v, CheckKind::reference) + count(v, CheckKind::cross);
}

int SceneReport::judged() const {
  return static_cast<int>(outcomes.size()) - skipped();
}

int run_report(const ReportOptions& o) {
  if (!o.from.empty() && !std::filesystem::is_directory(o.from)) {
    fmt::print(stderr, "report: --from {}: no such directory (it should hold runs/<scene>/...)\n",
               o.from.string());
    return 2;
  }
  std::filesystem::create_directories(o.out);
  std::vector<SceneReport> scenes;
  for (const auto& file : scene_files(o)) {
    const Scene scene = load_scene_file(file);
    if (scene.checks.empty() && scene.sweeps.empty()) continue;
    scenes.push_back(report_scene(file, o));
  }
  write_report_html(o.out / "index.html", scenes, o);
  write_report_markdown(o.out / "summary.md", scenes, o);
  int failed = 0, judged = 0, missing = 0;
  for (const auto& s : scenes) {
    failed += s.failed(), judged += s.judged();
    for (const auto& c : s.outcomes) {
      const auto v = c.verdict();
      if (v != CheckOutcome::Verdict::pass && v != CheckOutcome::Verdict::not_run) {
        fmt::print("{} {} / {} ({}): {}{}\n", c.verdict_text(), s.scene.name, c.solver,
                   check_kind_name(c.check.kind), c.detail,
                   c.check.open.empty() ? "" : " [" + c.check.open + "]");
      }
    }
    for (const auto& dir : s.missing) fmt::print("MISSING run {}: no summary.json\n", dir);
    for (const auto& w : s.sweeps) {
      for (const auto& p : w.points) {
        if (p.status == "failed") {
          fmt::print("FAIL {} / sweep {} point {}: {}\n", s.scene.name, w.spec.name, p.index,
                     p.reason);
          ++failed;
        }
      }
    }
    missing += static_cast<int>(s.missing.size());
  }
  for (int k = 0; k <= static_cast<int>(CheckKind::benchmark); ++k) {
    const auto kind = static_cast<CheckKind>(k);
    int pass = 0, fail = 0, open = 0, bench = 0;
    for (const auto& s : scenes) {
      pass += s.count(CheckOutcome::Verdict::pass, kind);
      fail += s.count(CheckOutcome::Verdict::fail, kind);
      open += s.count(CheckOutcome::Verdict::missed_open, kind);
      bench += s.count(CheckOutcome::Verdict::missed_benchmark, kind);
    }
    if (pass + fail + open + bench == 0) continue;
    fmt::print("report: {:>9} checks: {} passed, {} failed{}{}\n", check_kind_name(kind), pass,
               fail, open ? fmt::format(", {} open targets missed", open) : "",
               bench ? fmt::format(", {} benchmark targets missed", bench) : "");
  }
  int vpass = 0, vfail = 0;
  for (const auto& s : scenes) {
    vpass += s.validation(CheckOutcome::Verdict::pass);
    vfail += s.validation(CheckOutcome::Verdict::fail);
  }
  fmt::print("report: validation (reference and cross): {} passed, {} failed; {}\n", vpass, vfail,
             (o.out / "index.html").string());
  if (judged == 0) fmt::print("report: FAIL: no check was judged\n");
  if (missing > 0) fmt::print("report: FAIL: {} runs it was to read are missing\n", missing);
  return failed == 0 && judged > 0 && missing == 0 ? 0 : 2;
}

}  // namespace parallax
