#include "validation/bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/run.h"
#include "validation/checks.h"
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

// An ok run, or one that stopped unstable where the scene expects it on a state sound enough to
// measure (a solver's own bound, such as the label grid's distortion). The run loop's guard (NaN,
// Inf, energy growth) stops on a state it does not measure: no metrics, a failure either way.
bool is_measured(const Summary& s, const std::string& expect) {
  return s.status == "ok" || (s.status == "unstable" && expect == "unstable" && !s.metrics.empty());
}

// Each measured run against the other solvers' finest measured run, at the end time (or the
// output time both reached that is closest to it), on the common probe grid.
void cross_validate(std::vector<BenchRow>& rows) {
  const auto finest = finest_measured(rows);
  std::map<std::filesystem::path, Samples> cache;
  auto samples_of = [&](const BenchRow& r) -> const Samples* {
    const auto file = r.dir / "samples.csv";
    if (!std::filesystem::exists(file)) return nullptr;
    if (!cache.count(file)) cache[file] = read_samples(file);
    return &cache[file];
  };
  for (auto& r : rows) {
    const Samples* mine = r.measured() ? samples_of(r) : nullptr;
    if (!mine) continue;
    for (const BenchRow* best : finest) {
      const std::string& other = best->solver;
      if (other == r.solver) continue;
      const Samples* theirs = samples_of(*best);
      if (theirs) r.differences[other] = relative_l2_difference(*mine, *theirs, r.summary.time);
    }
  }
}

// The scenes' checks on the levels this bench ran (the first repeat of each); prints the verdicts
// and returns how many failed. A bench with --set changes the scene the checks were written for,
// so it judges none.
int judge_bench_checks(const std::vector<Scene>& scenes, const std::vector<BenchRow>& rows,
                       const BenchOptions& o) {
  if (!o.overrides.empty()) {
    fmt::print("checks: not judged (--set changes the scenes they were written for)\n");
    return 0;
  }
  int failed = 0;
  for (const Scene& scene : scenes) {
    SceneRuns runs;
    RunPlan plan;
    for (const auto& r : rows) {
      if (r.scene != scene.name) continue;
      runs[r.solver].push_back({r.level, r.summary, r.dir});
      plan[r.solver].push_back(r.level);
    }
    int counts[5] = {0, 0, 0, 0, 0};
    for (const auto& c : judge_checks(scene, runs, plan)) {
      const auto v = c.verdict();
      ++counts[static_cast<int>(v)];
      if (v != CheckOutcome::Verdict::pass && v != CheckOutcome::Verdict::not_run) {
        fmt::print("  {} {} / {} ({}): {}\n", c.verdict_text(), scene.name, c.solver,
                   check_kind_name(c.check.kind), c.detail);
      }
    }
    using V = CheckOutcome::Verdict;
    if (counts[int(V::pass)] + counts[int(V::fail)] + counts[int(V::missed_open)] +
            counts[int(V::missed_benchmark)] ==
        0) {
      continue;
    }
    fmt::print("checks of {}: {} passed, {} failed, {} targets missed, {} not on these levels\n",
               scene.name, counts[int(V::pass)], counts[int(V::fail)],
               counts[int(V::missed_open)] + counts[int(V::missed_benchmark)],
               counts[int(V::not_run)]);
    failed += counts[int(V::fail)];
  }
  return failed;
}

}  // namespace

std::vector<const BenchRow*> finest_measured(const std::vector<BenchRow>& rows) {
  std::vector<const BenchRow*> out;
  for (const auto& r : rows) {
    if (!r.measured()) continue;
    const auto f = std::find_if(out.begin(), out.end(),
                                [&](const BenchRow* b) { return b->solver == r.solver; });
    if (f == out.end()) {
      out.push_back(&r);
    } else if (r.level > (*f)->level) {
      *f = &r;
    }
  }
  return out;
}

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
bool BenchRow::measured() const {
  return is_measured(summary, expect);
}
bool BenchRow::failed() const {
  return !measured();
}
std::string BenchRow::status_text() const {
  if (summary.status == "unstable" && measured()) return "unstable (expected)";
  return summary.status;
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

std::map<std::string, double> shared_error_metrics(const Summary& s) {
  auto out = error_metrics(s);
  std::erase_if(out, [](const auto& m) { return m.first.find("_native") != std::string::npos; });
  return out;
}

int run_bench(const std::vector<std::string>& scene_files, const BenchOptions& o) {
  std::vector<BenchRow> all;
  std::vector<Scene> scenes;
  for (const auto& file : scene_files) {
    const Scene& scene = scenes.emplace_back(load_scene_file(file, o.overrides));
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
        row.expect = expected_status(scene, name);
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
          row.walls.push_back(s.wall_seconds);
          row.memories.push_back(s.peak_memory_mb);
          // A run that stopped as the scene expects is a measured result, repeated like an ok
          // one; a failed run is not repeated, its cost up to the stop is shown.
          if (s.status != "ok") {
            const bool as_expected = is_measured(s, row.expect);
            fmt::print("  {}{}: {}\n", s.status, as_expected ? " (expected)" : "", s.message);
            if (!as_expected) {
              row.summary = s;  // the row shows the failure, whichever repeat it was
              break;
            }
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
  const auto failed =
      std::count_if(all.begin(), all.end(), [](const BenchRow& r) { return r.failed(); });
  if (failed > 0) fmt::print("{} run(s) failed or stopped unexpectedly\n", failed);
  const int failed_checks = judge_bench_checks(scenes, all, o);
  return failed > 0 || failed_checks > 0 ? 2 : 0;
}

}  // namespace parallax
