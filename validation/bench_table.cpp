// bench.csv and the aligned table bench prints: the same numbers, for scripts and for people.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "validation/bench.h"

namespace parallax {

namespace {

std::string resolution_text(const ResolutionInfo& r) {
  if (r.particles > 0) return fmt::format("{} particles", r.particles);
  if (!r.cells.empty()) return fmt::format("{}", fmt::join(r.cells, "x"));
  return "-";
}

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : "";
}

template <class Get>
std::vector<std::string> union_keys(const std::vector<BenchRow>& rows, Get get) {
  std::set<std::string> keys;
  for (const auto& r : rows) {
    for (const auto& [k, v] : get(r)) keys.insert(k);
  }
  return {keys.begin(), keys.end()};
}

}  // namespace

std::string csv_cell(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

void write_bench_csv(const std::filesystem::path& file, const std::vector<BenchRow>& rows) {
  const auto metrics = union_keys(rows, [](const BenchRow& r) { return r.summary.metrics; });
  const auto errors = union_keys(rows, [](const BenchRow& r) { return r.summary.errors; });
  const auto diffs = union_keys(rows, [](const BenchRow& r) { return r.differences; });
  std::ofstream out(file);
  out << "scene,solver,level,resolution,unknowns,h,steps,time_s,end_time_s,ranks,repeats,"
         "wall_median_s,wall_spread,wall_min_s,wall_max_s,peak_memory_mb,status,expect,measured,"
         "message,run_dir";
  for (const auto& m : metrics) out << ",metric:" << m;
  for (const auto& e : errors) out << ",error:" << e;
  for (const auto& d : diffs) out << ",l2_vs_" << d;
  out << "\n";
  for (const auto& r : rows) {
    const Summary& s = r.summary;
    const auto [lo, hi] = r.walls.empty()
                              ? std::pair<double, double>{NAN, NAN}
                              : std::pair{*std::min_element(r.walls.begin(), r.walls.end()),
                                          *std::max_element(r.walls.begin(), r.walls.end())};
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.scene,
                       r.solver, r.level, resolution_text(s.resolution), s.resolution.unknowns,
                       number(s.resolution.h), s.steps, number(s.time), number(s.end_time),
                       s.mpi_ranks, r.walls.size(), number(r.wall_median()),
                       number(r.wall_spread()), number(lo), number(hi), number(r.memory_median()),
                       s.status, r.expect, r.measured() ? 1 : 0, csv_cell(s.message),
                       csv_cell(r.dir.string()));
    for (const auto& m : metrics) out << "," << (s.metrics.count(m) ? number(s.metrics.at(m)) : "");
    for (const auto& e : errors) out << "," << (s.errors.count(e) ? number(s.errors.at(e)) : "");
    for (const auto& d : diffs)
      out << "," << (r.differences.count(d) ? number(r.differences.at(d)) : "");
    out << "\n";
  }
}

namespace {

constexpr std::size_t table_width = 120;

// An error as a percentage, in at most 9 characters.
std::string percent(double v) {
  if (!std::isfinite(v)) return "-";
  const double p = 100 * v, a = std::abs(p);
  if (a == 0) return "0";
  if (a >= 1e-3 && a < 1e4) return fmt::format("{:.3g}", p);
  return fmt::format("{:.1e}", p);
}

const std::string ref_suffix = " (rel. to ref.)";

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A column heading of at most 12 characters for an error metric (the legend gives the full name).
std::string short_name(const std::string& metric) {
  static const std::map<std::string, std::string> known = {
      {"velocity_error_l2", "u L2"},
      {"kinetic_energy_decay_error", "KE decay"},
      {"phase_speed_error", "phase c"},
      {"position_error_max", "pos max"},
      {"surface_elevation_error", "surf elev"},
      {"jacobian_error_max", "J max"},
      {"cauchy_invariant_error_max", "Cauchy max"},
      {"front_position_error_max", "front max"},
      {"ghia_max_deviation", "Ghia max"},
      {"pressure_profile_error", "p profile"},
      {"density_error_max", "rho max"},
      {"isobar_deviation_max", "isobar max"},
      {"jacobian_pointwise_error_max", "J pt max"},
      {"jacobian_constraint_residual_max", "J res max"},
      {"jacobian_node_error", "J node"},
      {"weber_invariant_error_max", "Weber max"},
      {"orbit_radius_error", "orbit r"}};
  if (ends_with(metric, ref_suffix)) {
    return short_name(metric.substr(0, metric.size() - ref_suffix.size())) + " ref";
  }
  if (const auto k = known.find(metric); k != known.end()) return k->second;
  if (metric.size() <= 10) return metric;
  std::string out;
  std::size_t start = 0;
  while (start <= metric.size()) {
    const std::size_t end = std::min(metric.find('_', start), metric.size());
    const std::string word = metric.substr(start, end - start);
    if (word != "error" && !word.empty()) out += (out.empty() ? "" : " ") + word.substr(0, 3);
    start = end + 1;
  }
  return out.substr(0, 10);
}

using Table = std::vector<std::vector<std::string>>;

std::size_t column_width(const Table& table, std::size_t c) {
  std::size_t w = 0;
  for (const auto& line : table) w = std::max(w, line[c].size());
  return w;
}

// The chosen columns of a table, aligned: text columns (`left`) to the left, numbers to the right.
std::string render(const Table& table, const std::vector<std::size_t>& columns,
                   const std::vector<bool>& left) {
  std::vector<std::size_t> width;
  for (std::size_t c : columns) width.push_back(column_width(table, c));
  std::string out;
  for (const auto& line : table) {
    std::string text = " ";
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& cell = line[columns[c]];
      text += left[columns[c]] ? fmt::format(" {:<{}}", cell, width[c])
                               : fmt::format(" {:>{}}", cell, width[c]);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
  }
  return out;
}

// Words joined into lines of at most table_width characters, each line starting with `indent`.
std::string wrap(const std::vector<std::string>& items, const std::string& first,
                 const std::string& indent) {
  std::string out, line = first;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() ? "," : "");
    if (line.size() + 1 + item.size() > table_width && line.size() > indent.size()) {
      out += line + "\n";
      line = indent;
    }
    line += (line.empty() || line.back() == ' ' ? "" : " ") + item;
  }
  return out + line + "\n";
}

// log-log interpolation of (wall, error) points sorted by wall, at wall time t inside their range.
double interpolate(const std::vector<std::pair<double, double>>& pts, double t) {
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto [w0, e0] = pts[i];
    const auto [w1, e1] = pts[i + 1];
    if (t < w0 || t > w1) continue;
    if (w1 == w0) return std::min(e0, e1);
    const double f = std::log(t / w0) / std::log(w1 / w0);
    return std::exp(std::log(e0) + f * std::log(e1 / e0));
  }
  return pts.size() == 1 && pts[0].first == t ? pts[0].second : NAN;
}

std::string differences_matrix(const std::vector<BenchRow>& mine) {
  const auto finest = finest_measured(mine);
  const bool any = std::any_of(finest.begin(), finest.end(),
                               [](const BenchRow* r) { return !r->differences.empty(); });
  if (!any || finest.size() < 2) return "";
  Table table = {{""}};
  for (const BenchRow* b : finest) table[0].push_back(b->solver);
  for (const BenchRow* a : finest) {
    std::vector<std::string> line = {fmt::format("{} L{}", a->solver, a->level)};
    for (const BenchRow* b : finest) {
      const auto& d = a->differences;
      line.push_back(a == b ? "" : d.count(b->solver) ? percent(d.at(b->solver)) : "-");
    }
    table.push_back(line);
  }
  std::vector<std::size_t> columns(table[0].size());
  std::vector<bool> left(columns.size(), false);
  for (std::size_t c = 0; c < columns.size(); ++c) columns[c] = c;
  left[0] = true;
  return "  L2 difference of the sampled velocity, finest levels, % of the column solver's, at the "
         "end time\n  (or the output time both reached closest to it):\n" +
         render(table, columns, left);
}

}  // namespace

std::string bench_ranking(const std::vector<BenchRow>& mine) {
  // Ranked: the solvers other than the reference whose runs reached the end time.
  std::vector<std::string> ranked;
  for (const auto& r : mine) {
    if (r.solver == "exact" || r.summary.status != "ok") continue;
    if (std::find(ranked.begin(), ranked.end(), r.solver) == ranked.end())
      ranked.push_back(r.solver);
  }
  auto points = [&](const std::string& solver, const std::string& metric) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& r : mine) {
      if (r.solver != solver || r.summary.status != "ok") continue;
      const auto e = shared_error_metrics(r.summary);
      const double w = r.wall_median();
      if (e.count(metric) && std::isfinite(e.at(metric)) && e.at(metric) > 0 && w > 0)
        pts.emplace_back(w, e.at(metric));
    }
    std::sort(pts.begin(), pts.end());
    return pts;
  };
  // The main error metric: the first of the priority list (then name order) that the most ranked
  // solvers report, all of them if any does.
  std::vector<std::string> order = {"velocity_error_l2",          "surface_elevation_error",
                                    "phase_speed_error",          "position_error_max",
                                    "kinetic_energy_decay_error", "front_position_error_max",
                                    "ghia_max_deviation"};
  std::set<std::string> names;
  for (const auto& r : mine) {
    for (const auto& [k, v] : shared_error_metrics(r.summary)) names.insert(k);
  }
  for (const auto& n : names) {
    if (std::find(order.begin(), order.end(), n) == order.end()) order.push_back(n);
  }
  std::string metric;
  std::size_t best_count = 0;
  for (const auto& m : order) {
    std::size_t count = 0;
    for (const auto& s : ranked) count += points(s, m).empty() ? 0 : 1;
    if (count > best_count) best_count = count, metric = m;
  }
  const std::string head = "best for cost: ";
  if (best_count == 0) {
    return head +
           "none ranked (no solver but the reference reached the end time with an error "
           "metric)\n";
  }
  std::map<std::string, std::vector<std::pair<double, double>>> pts;
  for (const auto& s : ranked) {
    if (auto p = points(s, metric); !p.empty()) pts[s] = std::move(p);
  }
  const std::string name = short_name(metric) == metric ? metric : short_name(metric);
  if (pts.size() == 1) {
    const auto& [s, p] = *pts.begin();
    return head + fmt::format("{} (the only solver ranked; {} {} % at {:.3g} s wall)\n", s, name,
                              percent(p.back().second), p.back().first);
  }
  double lo = 0, hi = INFINITY;
  for (const auto& [s, p] : pts)
    lo = std::max(lo, p.front().first), hi = std::min(hi, p.back().first);
  std::vector<std::pair<double, std::string>> score;  // (value, solver)
  std::string how, unit;
  if (lo <= hi) {
    const double t = std::sqrt(lo * hi);
    for (const auto& [s, p] : pts) score.emplace_back(interpolate(p, t), s);
    how = fmt::format("{} at {:.3g} s wall (mid of the common range, log-log)", name, t);
    unit = " %";
  } else {
    for (const auto& [s, p] : pts) {
      double best = INFINITY;
      for (const auto& [w, e] : p) best = std::min(best, w * e);
      score.emplace_back(best, s);
    }
    how = fmt::format("min over levels of {} x wall (wall ranges disjoint)", name);
    unit = " % s";
  }
  std::sort(score.begin(), score.end());
  std::vector<std::string> values;
  for (const auto& [v, s] : score) values.push_back(fmt::format("{} {:.2g}{}", s, 100 * v, unit));
  const std::string line = head + score.front().second + "; " + how;
  const std::string full = line + ": " + fmt::format("{}", fmt::join(values, ", "));
  return (full.size() <= table_width ? full : line) + "\n";
}

std::string bench_table(const std::vector<BenchRow>& rows) {
  std::string out;
  std::vector<std::string> scenes;
  for (const auto& r : rows) {
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  }
  for (const auto& scene : scenes) {
    std::vector<BenchRow> mine;
    for (const auto& r : rows) {
      if (r.scene == scene) mine.push_back(r);
    }
    auto errs = union_keys(mine, [](const BenchRow& r) { return shared_error_metrics(r.summary); });
    // The errors most solvers report first (those compare them), then in name order.
    std::map<std::string, std::set<std::string>> reporting;
    for (const auto& r : mine) {
      for (const auto& [k, v] : shared_error_metrics(r.summary)) reporting[k].insert(r.solver);
    }
    std::stable_sort(errs.begin(), errs.end(), [&](const auto& a, const auto& b) {
      return reporting[a].size() > reporting[b].size();
    });
    Table table = {{"solver", "lvl", "resolution", "wall s", "spread", "status", "t s"}};
    std::vector<bool> left = {true, false, false, false, false, true, false};
    const std::size_t fixed = table[0].size();
    std::vector<std::string> legend = {"wall s = median wall time of the repeats",
                                       "t s = simulated time reached"};
    std::set<std::string> used;
    for (const auto& e : errs) {
      std::string head = short_name(e);
      for (int k = 2; used.count(head); ++k) head = short_name(e) + std::to_string(k);
      used.insert(head);
      if (head != e) legend.push_back(head + " = " + e);
      table[0].push_back(head);
      left.push_back(false);
    }
    for (const auto& r : mine) {
      const Summary& s = r.summary;
      std::vector<std::string> line = {
          r.solver,
          std::to_string(r.level),
          resolution_text(s.resolution),
          fmt::format("{:.3g}", r.wall_median()),
          r.walls.size() > 1 ? fmt::format("{:.0f}%", 100 * r.wall_spread()) : "-",
          r.status_text(),
          fmt::format("{:.3g}", s.time)};
      const auto e = shared_error_metrics(s);
      for (const auto& k : errs) line.push_back(e.count(k) ? percent(e.at(k)) : "-");
      table.push_back(line);
    }
    // The error columns in as many blocks as the width needs, each after solver and level.
    std::vector<std::vector<std::size_t>> blocks = {{}};
    std::size_t used_width = 1;
    for (std::size_t c = 0; c < fixed; ++c) {
      blocks[0].push_back(c);
      used_width += 1 + column_width(table, c);
    }
    const std::size_t key_width = 1 + 2 + column_width(table, 0) + column_width(table, 1);
    for (std::size_t c = fixed; c < table[0].size(); ++c) {
      const std::size_t w = 1 + column_width(table, c);
      if (used_width + w > table_width) {
        blocks.push_back({0, 1});
        used_width = key_width;
      }
      blocks.back().push_back(c);
      used_width += w;
    }
    out += fmt::format("scene {} (errors in %)\n", scene);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (b > 0) out += "\n";
      out += render(table, blocks[b], left);
    }
    if (!legend.empty()) out += wrap(legend, "  where", "   ");
    std::set<std::string> stopped;
    for (const auto& r : mine) {
      if (r.summary.status == "unstable" && r.measured()) stopped.insert(r.solver);
    }
    for (const auto& s : stopped) {
      out += fmt::format(
          "  {} stopped unstable as the scene expects: its errors are at the time it reached "
          "(t s)\n",
          s);
    }
    out += differences_matrix(mine);
    out += bench_ranking(mine) + "\n";
  }
  return out;
}

}  // namespace parallax
