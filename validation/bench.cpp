#include "validation/bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/run.h"
#include "validation/child_run.h"
#include "validation/figures.h"
#include "validation/registry.h"
#include "validation/samples.h"

namespace parallax {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<int> levels_to_run(const Scene& scene, const std::string& solver,
                               const BenchOptions& o) {
  const SolverBlock* block = scene.solver(solver);
  const int n = block ? static_cast<int>(block->levels.size()) : 0;
  std::vector<int> out;
  for (int i = 0; i < n; ++i) {
    const bool chosen = o.levels.empty()
                            ? (!o.quick || i < block->quick_levels)
                            : std::find(o.levels.begin(), o.levels.end(), i) != o.levels.end();
    if (chosen) out.push_back(i);
  }
  return out;
}

// Each run against the other solvers' finest run, at the end time, on the common probe grid.
void cross_validate(std::vector<BenchRow>& rows) {
  std::map<std::string, const BenchRow*> finest;
  for (const auto& r : rows) {
    if (r.summary.status != "ok") continue;
    auto& f = finest[r.solver];
    if (!f || r.level > f->level) f = &r;
  }
  std::map<std::filesystem::path, Samples> cache;
  auto samples_of = [&](const BenchRow& r) -> const Samples* {
    const auto file = r.dir / "samples.csv";
    if (!std::filesystem::exists(file)) return nullptr;
    if (!cache.count(file)) cache[file] = read_samples(file);
    return &cache[file];
  };
  for (auto& r : rows) {
    const Samples* mine = r.summary.status == "ok" ? samples_of(r) : nullptr;
    if (!mine) continue;
    for (const auto& [other, best] : finest) {
      if (other == r.solver) continue;
      const Samples* theirs = samples_of(*best);
      if (theirs) r.differences[other] = relative_l2_difference(*mine, *theirs, r.summary.time);
    }
  }
}

}  // namespace

double BenchRow::wall_median() const {
  return median(walls);
}
double BenchRow::memory_median() const {
  return median(memories);
}
double BenchRow::wall_spread() const {
  if (walls.empty()) return NAN;
  const auto [lo, hi] = std::minmax_element(walls.begin(), walls.end());
  return (*hi - *lo) / wall_median();
}

std::map<std::string, double> error_metrics(const Summary& s) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : s.metrics) {
    if (k.find("error") != std::string::npos || k.find("deviation") != std::string::npos)
      out[k] = v;
  }
  for (const auto& [k, v] : s.errors) out[k + " (rel. to ref.)"] = v;
  return out;
}

int run_bench(const std::vector<std::string>& scene_files, const BenchOptions& o) {
  std::vector<BenchRow> all;
  bool all_ok = true;
  for (const auto& file : scene_files) {
    const Scene scene = load_scene_file(file, o.overrides);
    std::vector<BenchRow> rows;
    for (const auto& name : solver_names()) {
      if (!o.solvers.empty() &&
          std::find(o.solvers.begin(), o.solvers.end(), name) == o.solvers.end()) {
        continue;
      }
      const auto solver = make_solver(name);
      const Support support = solver->supports(scene);
      if (!support.ok) {
        fmt::print("{}: {} skipped: {}\n", scene.name, name, support.reason);
        continue;
      }
      const int run_ranks = solver->distributed(scene) ? o.ranks : 1;
      for (int level : levels_to_run(scene, name, o)) {
        BenchRow row;
        row.scene = scene.name, row.solver = name, row.level = level;
        for (int k = 0; k < o.repeat; ++k) {
          const auto dir =
              o.out / scene.name / fmt::format("{}-L{}", name, level) / fmt::format("r{}", k);
          fmt::print("{}: {} level {} run {}/{} ...\n", scene.name, name, level, k + 1, o.repeat);
          std::fflush(stdout);
          ChildRun child{file, name, level, dir, o.overrides, {"--no-fields"}};
          child.ranks = run_ranks;
          if (k == 0) child.extra.push_back(fmt::format("--sample-grid {}", o.sample_grid));
          const Summary s = run_child(child);
          if (k == 0) row.summary = s, row.dir = dir;
          // An unstable or failed run is not repeated; its cost up to the stop is shown.
          row.walls.push_back(s.wall_seconds);
          row.memories.push_back(s.peak_memory_mb);
          if (s.status != "ok") {
            fmt::print("  {}: {}\n", s.status, s.message);
            all_ok = false;
            break;
          }
        }
        rows.push_back(std::move(row));
      }
    }
    cross_validate(rows);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  std::filesystem::create_directories(o.out);
  write_bench_csv(o.out / "bench.csv", all);
  fmt::print("\n{}\nbench.csv: {}\n", bench_table(all), (o.out / "bench.csv").string());
  if (o.figures) draw_figures("bench_figures.py", {(o.out / "bench.csv").string(), o.out.string()});
  return all_ok ? 0 : 2;
}

}  // namespace parallax
