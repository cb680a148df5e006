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

std::string csv_cell(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

}  // namespace

void write_bench_csv(const std::filesystem::path& file, const std::vector<BenchRow>& rows) {
  const auto metrics = union_keys(rows, [](const BenchRow& r) { return r.summary.metrics; });
  const auto errors = union_keys(rows, [](const BenchRow& r) { return r.summary.errors; });
  const auto diffs = union_keys(rows, [](const BenchRow& r) { return r.differences; });
  std::ofstream out(file);
  out << "scene,solver,level,resolution,unknowns,h,steps,ranks,repeats,wall_median_s,wall_spread,"
         "wall_min_s,wall_max_s,peak_memory_mb,status,message,run_dir";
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
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.scene, r.solver,
                       r.level, resolution_text(s.resolution), s.resolution.unknowns,
                       number(s.resolution.h), s.steps, s.mpi_ranks, r.walls.size(),
                       number(r.wall_median()), number(r.wall_spread()), number(lo), number(hi),
                       number(r.memory_median()), s.status, csv_cell(s.message),
                       csv_cell(r.dir.string()));
    for (const auto& m : metrics) out << "," << (s.metrics.count(m) ? number(s.metrics.at(m)) : "");
    for (const auto& e : errors) out << "," << (s.errors.count(e) ? number(s.errors.at(e)) : "");
    for (const auto& d : diffs)
      out << "," << (r.differences.count(d) ? number(r.differences.at(d)) : "");
    out << "\n";
  }
}

std::string bench_table(const std::vector<BenchRow>& rows) {
  std::string out;
  std::set<std::string> scenes;
  for (const auto& r : rows) scenes.insert(r.scene);
  for (const auto& scene : scenes) {
    std::vector<BenchRow> mine;
    for (const auto& r : rows) {
      if (r.scene == scene) mine.push_back(r);
    }
    const auto errs = union_keys(mine, [](const BenchRow& r) { return error_metrics(r.summary); });
    const auto diffs = union_keys(mine, [](const BenchRow& r) { return r.differences; });
    std::vector<std::string> head = {"solver",          "level",  "resolution", "steps", "ranks",
                                     "wall s (median)", "spread", "memory MB",  "status"};
    for (const auto& e : errs) head.push_back(e);
    for (const auto& d : diffs) head.push_back("L2 vs " + d);
    std::vector<std::vector<std::string>> table = {head};
    for (const auto& r : mine) {
      const Summary& s = r.summary;
      std::vector<std::string> line = {r.solver,
                                       std::to_string(r.level),
                                       resolution_text(s.resolution),
                                       std::to_string(s.steps),
                                       std::to_string(s.mpi_ranks),
                                       fmt::format("{:.4g}", r.wall_median()),
                                       fmt::format("{:.0f}%", 100 * r.wall_spread()),
                                       fmt::format("{:.0f}", r.memory_median()),
                                       s.status};
      const auto e = error_metrics(s);
      for (const auto& k : errs) line.push_back(e.count(k) ? fmt::format("{:.3e}", e.at(k)) : "-");
      for (const auto& k : diffs) {
        line.push_back(r.differences.count(k) ? fmt::format("{:.3e}", r.differences.at(k)) : "-");
      }
      table.push_back(line);
    }
    std::vector<std::size_t> width(head.size(), 0);
    for (const auto& line : table) {
      for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
    }
    out += fmt::format("scene {}\n", scene);
    for (const auto& line : table) {
      std::string text = " ";
      for (std::size_t c = 0; c < line.size(); ++c)
        text += fmt::format(" {:>{}}", line[c], width[c]);
      out += text + "\n";
    }
    out += "\n";
  }
  return out;
}

}  // namespace parallax
