// The report's pages: index.html for people, summary.md for a pull request or a terminal.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>

#include "core/run_header.h"
#include "validation/figures.h"
#include "validation/report.h"

namespace parallax {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buffer;
}

std::string provenance(const ReportOptions& o) {
  const std::string mode = o.quick ? "quick (each solver's CI-sized levels)" : "full (every level)";
  if (!o.from.empty()) {
    return fmt::format("{} report made on {} from the saved runs in <code>{}</code>", mode,
                       now_text(), escape(o.from.string()));
  }
  return fmt::format(
      "{} report made on {}; every number below comes from a run made by this "
      "invocation",
      mode, now_text());
}

const std::map<CheckOutcome::Verdict, const char*>& verdict_css() {
  static const std::map<CheckOutcome::Verdict, const char*> css = {
      {CheckOutcome::Verdict::pass, "pass"},
      {CheckOutcome::Verdict::fail, "fail"},
      {CheckOutcome::Verdict::missed_open, "open"},
      {CheckOutcome::Verdict::missed_benchmark, "open"},
      {CheckOutcome::Verdict::not_run, "skip"}};
  return css;
}

const char* kind_heading(CheckKind kind) {
  switch (kind) {
    case CheckKind::reference:
      return "Reference checks: against analytic or published data";
    case CheckKind::cross:
      return "Cross checks: solver against solver on this scene";
    case CheckKind::residual:
      return "Residual checks: a solver's own constraint (not counted as validation)";
    case CheckKind::health:
      return "Health checks: the run's own soundness (not counted as validation)";
    case CheckKind::benchmark:
      break;
  }
  return "Benchmarks: machine-dependent throughput, reported and never failing";
}

std::string checks_table(const SceneReport& r, CheckKind kind) {
  std::string rows;
  for (const auto& c : r.outcomes) {
    if (c.check.kind != kind) continue;
    std::string levels =
        c.check.levels.empty() ? "all run" : fmt::format("{}", fmt::join(c.check.levels, ", "));
    if (!c.check.against.empty()) {
      levels += fmt::format(" vs {} {}", c.check.against,
                            c.check.against_level ? std::to_string(*c.check.against_level)
                                                  : std::string("(finest run)"));
    }
    const std::string open = c.check.open.empty() ? "" : " [" + c.check.open + "]";
    const std::string result = fmt::format("<td class={}>{}{}</td>", verdict_css().at(c.verdict()),
                                           c.verdict_text(), escape(open));
    rows += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>{}<td>{}</td></tr>\n", c.solver,
        c.check.metric, levels, escape(bound_text(c.check)), escape(c.detail), result,
        escape(c.check.about));
  }
  if (rows.empty()) return "";
  return fmt::format(
      "<h4>{}</h4>\n<table><tr><th>solver</th><th>metric</th><th>levels</th><th>tolerance</th>"
      "<th>measured</th><th>result</th><th>what it checks</th></tr>\n{}</table>\n",
      kind_heading(kind), rows);
}

// Per metric of the scene's cross checks: a solver x solver matrix of the measured differences
// with their bounds (rows: the solver judged, columns: the one it is compared with).
std::string cross_matrices(const SceneReport& r) {
  std::map<std::string, std::map<std::pair<std::string, std::string>, const CheckOutcome*>> cells;
  std::map<std::string, std::vector<std::string>> rows, cols;
  auto add = [](std::vector<std::string>& v, const std::string& x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const auto& c : r.outcomes) {
    if (c.check.kind != CheckKind::cross) continue;
    cells[c.check.metric][{c.solver, c.check.against}] = &c;
    add(rows[c.check.metric], c.solver);
    add(cols[c.check.metric], c.check.against);
  }
  std::string out;
  for (const auto& [metric, by_pair] : cells) {
    out += fmt::format("<p><b>{}</b>{}</p>\n<table><tr><th></th>", metric,
                       metric == "velocity_difference_l2"
                           ? ": largest RMS velocity difference over the shared output times, in "
                             "units of the scene's velocity"
                       : metric == "wake_velocity_difference_l2"
                           ? ": RMS velocity difference on the line 2 D behind the body at the "
                             "last shared output time, in units of the scene's velocity"
                           : ": relative difference of the two solvers' values");
    for (const auto& b : cols[metric]) out += fmt::format("<th>against {}</th>", b);
    out += "</tr>\n";
    for (const auto& a : rows[metric]) {
      out += fmt::format("<tr><th>{}</th>", a);
      for (const auto& b : cols[metric]) {
        const auto it = by_pair.find({a, b});
        if (it == by_pair.end()) {
          out += "<td>-</td>";
          continue;
        }
        const CheckOutcome& c = *it->second;
        const std::string value = c.in_plan && std::isfinite(c.value)
                                      ? fmt::format("{:.3g}", c.value)
                                      : std::string(c.in_plan ? "missing" : "not run");
        out += fmt::format("<td class={}>{} ({})</td>", verdict_css().at(c.verdict()), value,
                           escape(bound_text(c.check)));
      }
      out += "</tr>\n";
    }
    out += "</table>\n";
  }
  return out;
}

std::string tally(const SceneReport& r) {
  using V = CheckOutcome::Verdict;
  std::string out =
      fmt::format("validation {} passed, {} failed", r.validation(V::pass), r.validation(V::fail));
  const int other_pass = r.passed() - r.validation(V::pass),
            other_fail = r.failed() - r.validation(V::fail);
  if (other_pass + other_fail > 0) {
    out += fmt::format("; residual/health {} passed, {} failed", other_pass, other_fail);
  }
  if (r.missed_open()) out += fmt::format("; {} open targets missed", r.missed_open());
  if (r.skipped()) out += fmt::format("; {} not run", r.skipped());
  if (!r.missing.empty()) out += fmt::format("; {} runs missing", r.missing.size());
  return out;
}

std::string resolution_text(const Summary& s) {
  return s.resolution.particles > 0 ? fmt::format("{} particles", s.resolution.particles)
                                    : fmt::format("{}", fmt::join(s.resolution.cells, " &times; "));
}

std::string runs_table(const SceneReport& r) {
  std::string out =
      "<table><tr><th>solver</th><th>level</th><th>resolution</th><th>steps</th>"
      "<th>wall s</th><th>status</th><th>metrics</th></tr>\n";
  for (const auto& [solver, runs] : r.runs) {
    for (const auto& run : runs) {
      const Summary& s = run.summary;
      std::string metrics;
      for (const auto& [k, v] : s.metrics) metrics += fmt::format("{} = {:.4g}<br>", k, v);
      for (const auto& [k, v] : s.errors)
        metrics += fmt::format("<i>error of {}</i> = {:.3g}<br>", k, v);
      const std::string res = resolution_text(s);
      out += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.3g}</td><td>{}</td>"
          "<td class=small>{}{}</td></tr>\n",
          solver, run.level, res, s.steps, s.wall_seconds, s.status, metrics,
          s.message.empty() ? "" : "<br>" + escape(s.message));
    }
  }
  return out + "</table>\n";
}

std::string orders_table(const SceneReport& r) {
  if (r.orders.empty()) return "<p>No convergence order: fewer than two levels were run.</p>\n";
  std::string out = "<table><tr><th>solver</th><th>metric</th><th>observed order</th></tr>\n";
  for (const auto& [solver, metrics] : r.orders) {
    for (const auto& [m, order] : metrics) {
      // Ghia's tables come from a 129^2 grid: their own error (about 1e-2 of the lid speed at
      // Re 1000 against Botella & Peyret's spectral extrema) dominates a fine run's deviation.
      const char* note = m == "ghia_max_deviation"
                             ? " (the reference's own error dominates: Ghia's 129^2 tables)"
                             : "";
      out +=
          fmt::format("<tr><td>{}</td><td>{}{}</td><td>{:.2f}</td></tr>\n", solver, m, note, order);
    }
  }
  return out + "</table>\n";
}

std::string scene_section(const SceneReport& r) {
  const Scene& s = r.scene;
  std::string out =
      fmt::format("<h2 id=\"{0}\">{0} <span class=tally>{1}</span></h2>\n<p>{2}</p>\n", s.name,
                  tally(r), escape(s.about));
  out += fmt::format("<p><b>Reference:</b> {}. <b>Scene:</b> <code>{}</code></p>\n",
                     escape(s.reference.source.empty() ? "none stated" : s.reference.source),
                     escape(r.file));
  out += "<details><summary>dimensionless groups</summary><pre>" + escape(describe_groups(s)) +
         "</pre></details>\n";
  out += "<h3>Checks</h3>\n";
  for (int k = 0; k <= static_cast<int>(CheckKind::benchmark); ++k) {
    out += checks_table(r, static_cast<CheckKind>(k));
  }
  if (const std::string m = cross_matrices(r); !m.empty()) {
    out += "<h3>Solver against solver</h3>\n" + m;
  }
  if (!r.missing.empty()) {
    out += "<p class=fail>Runs asked for and missing: " +
           escape(fmt::format("{}", fmt::join(r.missing, ", "))) + "</p>\n";
  }
  out += "<h3>Observed convergence orders</h3>\n" + orders_table(r);
  out += "<h3>Runs</h3>\n" + runs_table(r);
  if (!r.figures.empty()) out += "<h3>Figures</h3>\n";
  for (const auto& f : r.figures) out += fmt::format("<img src=\"{0}\" alt=\"{0}\">\n", f);
  out += "<h3>Regenerate</h3>\n<pre>";
  for (const auto& c : r.commands) out += escape(c) + "\n";
  return out + "</pre>\n";
}

// The turbulence scenes side by side: each run's energy, enstrophy, spectrum against the spectral
// reference, the scheme's own dissipation, the labels' survival and the vortex count, and the
// spectra figures.
std::string turbulence_section(const std::vector<SceneReport>& scenes) {
  std::string out;
  // A metric the run did not report, or reported as NaN (not computed: SPH monitors no
  // enstrophy), is a dash.
  auto cell = [](const Summary& s, const char* key, const char* format = "{:.4g}") {
    const auto it = s.metrics.find(key);
    return it == s.metrics.end() || !std::isfinite(it->second)
               ? std::string("&ndash;")
               : fmt::format(fmt::runtime(format), it->second);
  };
  for (const auto& r : scenes) {
    if (!r.scene.initial_as<TurbulenceState>() && !r.scene.initial_as<ShearLayerState>()) continue;
    out += fmt::format("<h3><a href=\"#{0}\">{0}</a></h3>\n", r.scene.name);
    out +=
        "<table><tr><th>solver</th><th>level</th><th>resolution</th><th>wall s</th>"
        "<th>status (t)</th><th>kinetic energy</th><th>enstrophy</th><th>spectrum_error</th>"
        "<th>departure k</th><th>numerical dissipation</th><th>labels tangle at (s)</th>"
        "<th>vortices</th></tr>\n";
    for (const auto& [solver, runs] : r.runs) {
      for (const auto& run : runs) {
        const Summary& s = run.summary;
        std::string error = "&ndash;", departure = "&ndash;";
        for (const auto& row : r.spectra) {
          if (row.solver != solver || row.level != run.level) continue;
          error = fmt::format("{:.3g}", row.spectrum_error);
          departure = fmt::format("{:.3g}", row.departure);
        }
        const std::string res = resolution_text(s);
        out += fmt::format(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.3g}</td><td>{} ({:.4g} "
            "s)</td><td>{}</td>"
            "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            solver, run.level, res, s.wall_seconds, s.status, s.time, cell(s, "kinetic_energy"),
            cell(s, "enstrophy"), error, departure,
            cell(s, "numerical_dissipation_fraction", "{:.2e}"), cell(s, "distortion_time"),
            cell(s, "vortex_count", "{:.0f}"));
      }
    }
    out += "</table>\n";
    if (!r.spectrum_reference.empty()) {
      out += "<p>Spectra against " + r.spectrum_reference +
             " (spectrum_error: the largest |log E/E_ref| over the shells up to a third of the "
             "coarser cut-off; departure: the first shell where E leaves E_ref by a factor "
             "2).</p>\n";
    }
    for (const auto& f : r.figures) {
      if (f.find("_spectra") != std::string::npos)
        out += fmt::format("<img src=\"{0}\" alt=\"{0}\">\n", f);
    }
  }
  for (const auto& r : scenes) {
    if (!r.scene.initial_as<TaylorGreen3DState>()) continue;
    out += fmt::format("<h3><a href=\"#{0}\">{0}</a></h3>\n", r.scene.name);
    out +=
        "<p>Against the 512<sup>3</sup> DNS: the dissipation rate -dE/dt of the monitored energy, "
        "its peak and when, the largest difference over t &le; 20 (over the DNS peak), the "
        "energy's, and the share of the decay at the peak that is the scheme's, 1 - 2&nu;Z / "
        "(-dE/dt) (a dash where the solver monitors no enstrophy).</p>\n"
        "<table><tr><th>solver</th><th>level</th><th>resolution</th><th>wall s</th>"
        "<th>status (t)</th><th>peak -dE/dt</th><th>at t</th><th>peak error</th>"
        "<th>time error</th><th>dissipation_error_max</th><th>energy_error_max</th>"
        "<th>E(5)</th><th>numerical share at peak</th></tr>\n";
    for (const auto& [solver, runs] : r.runs) {
      for (const auto& run : runs) {
        const Summary& s = run.summary;
        out += fmt::format(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.3g}</td><td>{} ({:.4g} s)</td><td>{}</td>"
            "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            solver, run.level, resolution_text(s), s.wall_seconds, s.status, s.time,
            cell(s, "dissipation_peak", "{:.5f}"), cell(s, "dissipation_peak_time", "{:.3f}"),
            cell(s, "dissipation_peak_error", "{:.3g}"),
            cell(s, "dissipation_peak_time_error", "{:.3g}"),
            cell(s, "dissipation_error_max", "{:.3g}"), cell(s, "energy_error_max", "{:.3g}"),
            cell(s, "kinetic_energy_at_t5", "{:.6f}"),
            cell(s, "numerical_dissipation_at_peak", "{:.2e}"));
      }
    }
    out += "</table>\n";
    for (const auto& f : r.figures) {
      if (f.find("_dissipation") != std::string::npos)
        out += fmt::format("<img src=\"{0}\" alt=\"{0}\">\n", f);
    }
  }
  return out.empty() ? out : "<h2 id=\"turbulence\">Turbulence</h2>\n" + out;
}

// The scenes' sweeps: per sweep, its stability map (or metrics against the value), the error
// against cost, and per row of the map the measured edge (the last value up to which every point
// ended ok, the first that did not) beside the solver's own bound (the last value it takes without
// --beyond-bounds), their ratio, and the points that failed.
std::string stability_section(const std::vector<SceneReport>& scenes) {
  std::string out;
  auto value = [](const std::optional<double>& v) {
    return v ? fmt::format("{:.4g}", *v) : std::string("&ndash;");
  };
  for (const auto& r : scenes) {
    for (const auto& w : r.sweeps) {
      std::string keys;
      for (const auto& a : w.spec.axes) keys += (keys.empty() ? "" : " &times; ") + a.key;
      out += fmt::format("<h3><a href=\"#{0}\">{0}</a>: {1} ({2}, level {3})</h3>\n", r.scene.name,
                         escape(keys), w.spec.solver, w.spec.level);
      if (!w.spec.about.empty()) out += "<p>" + escape(w.spec.about) + "</p>\n";
      out += "<pre>" + escape(w.command) + "</pre>\n";
      if (!w.run) {
        out += "<p class=skip>Not run: sweeps run in the full report (parallax report).</p>\n";
        continue;
      }
      int count[4] = {0, 0, 0, 0};
      const char* names[] = {"ok", "unstable", "refused", "failed"};
      for (const auto& p : w.points) {
        for (int i = 0; i < 4; ++i) count[i] += p.status == names[i];
      }
      out += fmt::format(
          "<p>{} points: {} ok, {} unstable, {} refused, <span{}>{} failed</span>.</p>\n",
          w.points.size(), count[0], count[1], count[2], count[3] ? " class=fail" : "", count[3]);
      if (!w.edges.empty()) {
        out += fmt::format(
            "<table><tr><th>{}</th><th>last ok {}</th><th>first not ok</th><th>solver's bound "
            "(last taken)</th><th>first refused</th><th>measured / bound</th><th>last ok: step / "
            "stable step</th></tr>\n",
            w.spec.axes.size() > 1 ? escape(w.spec.axes[1].key) : "", escape(w.spec.axes[0].key));
        for (const auto& e : w.edges) {
          const std::string ratio = e.last_ok && e.last_within_bounds && *e.last_within_bounds > 0
                                        ? fmt::format("{:.3g}", *e.last_ok / *e.last_within_bounds)
                                        : std::string("&ndash;");
          out += fmt::format(
              "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
              "</tr>\n",
              escape(e.row), value(e.last_ok), value(e.first_not_ok), value(e.last_within_bounds),
              value(e.first_beyond_bounds), ratio, value(e.last_ok_step_over_bound));
        }
        out += "</table>\n";
      }
      for (const auto& p : w.points) {
        if (p.status == "failed") {
          out += fmt::format("<p class=fail>point {}: {}</p>\n", p.index, escape(p.reason));
        }
      }
      for (const auto& f : w.figures) out += fmt::format("<img src=\"{0}\" alt=\"{0}\">\n", f);
    }
  }
  return out.empty() ? out : "<h2 id=\"stability\">Stability</h2>\n" + out;
}

// Per scene and in total, the verdicts of each kind of check (validation: reference and cross).
std::string totals_table(const std::vector<SceneReport>& scenes) {
  using V = CheckOutcome::Verdict;
  std::string out =
      "<table><tr><th rowspan=2>scene</th><th colspan=2>reference</th><th colspan=2>cross</th>"
      "<th colspan=2>residual</th><th colspan=2>health</th><th>benchmark</th>"
      "<th rowspan=2>open targets missed</th><th rowspan=2>not run</th>"
      "<th rowspan=2>runs missing</th></tr>\n<tr>";
  for (int k = 0; k < 4; ++k) out += "<th>passed</th><th>failed</th>";
  out += "<th>passed / missed</th></tr>\n";
  auto row = [](const std::string& name, auto count, int open, int skipped, std::size_t missing) {
    std::string line = "<tr><td>" + name + "</td>";
    for (int k = 0; k < 4; ++k) {
      const int fail = count(V::fail, static_cast<CheckKind>(k));
      line += fmt::format("<td>{}</td><td{}>{}</td>", count(V::pass, static_cast<CheckKind>(k)),
                          fail ? " class=fail" : "", fail);
    }
    line += fmt::format("<td>{} / {}</td><td{}>{}</td><td>{}</td><td{}>{}</td></tr>\n",
                        count(V::pass, CheckKind::benchmark),
                        count(V::missed_benchmark, CheckKind::benchmark), open ? " class=open" : "",
                        open, skipped, missing ? " class=fail" : "", missing);
    return line;
  };
  int open = 0, skipped = 0;
  std::size_t missing = 0;
  for (const auto& r : scenes) {
    out += row(
        fmt::format("<a href=\"#{0}\">{0}</a>", r.scene.name),
        [&](V v, CheckKind k) { return r.count(v, k); }, r.missed_open(), r.skipped(),
        r.missing.size());
    open += r.missed_open(), skipped += r.skipped(), missing += r.missing.size();
  }
  out += row(
      "<b>total</b>",
      [&](V v, CheckKind k) {
        int n = 0;
        for (const auto& r : scenes) n += r.count(v, k);
        return n;
      },
      open, skipped, missing);
  return out + "</table>\n";
}

}  // namespace

void write_report_html(const std::filesystem::path& file, const std::vector<SceneReport>& scenes,
                       const ReportOptions& o) {
  std::ofstream out(file);
  out << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Parallax validation "
         "report</title>\n"
         "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em}"
         "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:3px "
         "8px;"
         "vertical-align:top}th{background:#eee}.pass{background:#cfc}.fail{background:#fcc;font-"
         "weight:"
         "bold}.open{background:#fe9}.skip{background:#eee}.small{font-size:85%}.tally{font-size:"
         "60%;color:#555}img{max-"
         "width:"
         "100%;margin:0.5em "
         "0}pre{background:#f6f6f6;padding:0.5em;overflow-x:auto}</style></head><body>\n";
  out << "<h1>Parallax validation report</h1>\n<p>" << provenance(o) << ".</p>\n";
  const auto python = figure_python();
  out << "<p>Figures: "
      << (python ? "matplotlib, run by " + *python : "none (no Python with matplotlib)")
      << ". Regenerate the whole page with <code>parallax report" << (o.quick ? " --quick" : "")
      << " --out " << escape(o.out.string()) << "</code>.</p>\n"
      << totals_table(scenes) << turbulence_section(scenes) << stability_section(scenes);
  for (const auto& r : scenes) out << scene_section(r);
  out << "</body></html>\n";
}

void write_report_markdown(const std::filesystem::path& file,
                           const std::vector<SceneReport>& scenes, const ReportOptions& o) {
  std::ofstream out(file);
  out << "# Parallax validation report (" << (o.quick ? "quick" : "full") << ", " << now_text()
      << ")\n\n"
      << "| scene | checks |\n|---|---|\n";
  for (const auto& r : scenes) out << fmt::format("| {} | {} |\n", r.scene.name, tally(r));
  out << "\n";
  for (const auto& r : scenes) {
    for (const auto& c : r.outcomes) {
      if (c.verdict() == CheckOutcome::Verdict::not_run) continue;
      const std::string result = c.passed ? "pass" : fmt::format("**{}**", c.verdict_text());
      out << fmt::format("- {} {} / {} ({}): {}{}\n", result, r.scene.name, c.solver,
                         check_kind_name(c.check.kind), c.detail,
                         c.check.open.empty() ? "" : " [" + c.check.open + "]");
    }
    for (const auto& dir : r.missing) out << fmt::format("- **MISSING** run {}\n", dir);
    for (const auto& w : r.sweeps) {
      if (!w.run) continue;
      for (const auto& e : w.edges) {
        out << fmt::format(
            "- sweep {} / {} {}{}: last ok {} = {}, solver's bound {}\n", r.scene.name, w.spec.name,
            w.spec.axes.size() > 1 ? w.spec.axes[1].key + " = " : "", e.row, w.spec.axes[0].key,
            e.last_ok ? fmt::format("{:.4g}", *e.last_ok) : "none",
            e.last_within_bounds ? fmt::format("{:.4g}", *e.last_within_bounds) : "none");
      }
      for (const auto& p : w.points) {
        if (p.status == "failed") {
          out << fmt::format("- **FAIL** sweep {} / {} point {}: {}\n", r.scene.name, w.spec.name,
                             p.index, p.reason);
        }
      }
    }
  }
}

}  // namespace parallax
