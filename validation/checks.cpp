#include "validation/checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/run.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"

namespace parallax {

std::vector<LevelRun> run_levels(const Scene& scene, const std::string& solver_name,
                                 const std::vector<int>& levels,
                                 const std::filesystem::path& out_root, bool fields) {
  std::vector<int> which = levels;
  if (which.empty()) {
    const SolverBlock* block = scene.solver(solver_name);
    const int n = block ? static_cast<int>(block->levels.size()) : 0;
    for (int i = 0; i < n; ++i) which.push_back(i);
  }
  std::vector<LevelRun> out;
  for (int level : which) {
    auto solver = make_solver(solver_name);
    RunOptions options;
    options.level = level;
    options.out_dir = out_root / fmt::format("{}-L{}", solver_name, level);
    options.progress = false;
    options.header = false;
    options.write_fields = fields;
    options.run_metrics = run_metrics;
    const RunResult r = run(scene, *solver, options);
    out.push_back({level, r.summary, r.dir});
  }
  return out;
}

CheckOutcome::Verdict CheckOutcome::verdict() const {
  if (!applicable) return Verdict::not_run;
  if (passed) return Verdict::pass;
  return check.open.empty() ? Verdict::fail : Verdict::missed_open;
}

const char* CheckOutcome::verdict_text() const {
  switch (verdict()) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "FAIL";
    case Verdict::missed_open:
      return "MISSED (open target)";
    case Verdict::not_run:
      break;
  }
  return "not run";
}

namespace {

// The abscissa of a convergence study: h, or the fixed dt when every level has the same h.
std::vector<double> abscissae(const Scene& scene, const std::string& solver,
                              const std::vector<LevelRun>& runs) {
  std::vector<double> h;
  for (const auto& r : runs) h.push_back(r.summary.resolution.h);
  const bool same_h = std::all_of(h.begin(), h.end(), [&](double v) {
    return std::abs(v - h.front()) <= 1e-12 * std::abs(h.front());
  });
  if (!same_h) return h;
  std::vector<double> dt;
  for (const auto& r : runs) {
    const Resolution& level = scene.level(solver, r.level);
    dt.push_back(level.dt.value_or(scene.time.dt.value_or(NAN)));
  }
  return dt;
}

bool selected(const Check& c, int level) {
  return c.levels.empty() || std::find(c.levels.begin(), c.levels.end(), level) != c.levels.end();
}

CheckOutcome judge_bound(const Check& c, const std::string& solver,
                         const std::vector<LevelRun>& runs) {
  CheckOutcome o;
  o.check = c, o.solver = solver;
  bool all = true;
  // How far a value lies on the wrong side of the bounds (a band takes the nearer edge's side).
  auto excess = [&](double v) {
    double e = -INFINITY;
    if (c.below) e = std::max(e, v - *c.below);
    if (c.above) e = std::max(e, *c.above - v);
    return e;
  };
  double worst = NAN;
  int worst_level = -1, used = 0;
  for (int level : c.levels) {
    all = all &&
          std::any_of(runs.begin(), runs.end(), [&](const auto& r) { return r.level == level; });
  }
  for (const auto& r : runs) {
    if (!selected(c, r.level)) continue;
    const auto it = r.summary.metrics.find(c.metric);
    if (r.summary.status != "ok") {
      o.applicable = true;
      o.detail = fmt::format("level {} ended {}: {}", r.level, r.summary.status, r.summary.message);
      return o;
    }
    if (it == r.summary.metrics.end()) continue;
    ++used;
    const double v = it->second;
    // The first value, then any worse one; a NaN is the worst and stays.
    const bool first = worst_level < 0;
    if (first || (!std::isnan(worst) && (std::isnan(v) || excess(v) > excess(worst)))) {
      worst = v, worst_level = r.level;
    }
  }
  o.applicable = used > 0 && all;
  if (!o.applicable) {
    o.detail = used == 0 ? "no run reported " + c.metric : "not every level it names was run";
    return o;
  }
  o.value = worst;
  o.passed =
      std::isfinite(worst) && (!c.below || worst <= *c.below) && (!c.above || worst >= *c.above);
  const std::string bound = c.below && c.above
                                ? fmt::format("in [{:.6g}, {:.6g}]", *c.above, *c.below)
                            : c.below ? fmt::format("<= {:.4g}", *c.below)
                                      : fmt::format(">= {:.4g}", *c.above);
  o.detail = fmt::format("{} = {:.6g} {} (worst: level {})", c.metric, worst, bound, worst_level);
  return o;
}

CheckOutcome judge_order(const Scene& scene, const Check& c, const std::string& solver,
                         const std::vector<LevelRun>& runs) {
  CheckOutcome o;
  o.check = c, o.solver = solver;
  std::vector<LevelRun> chosen;
  for (const auto& r : runs) {
    if (selected(c, r.level)) chosen.push_back(r);
  }
  const std::size_t needed = c.levels.empty() ? 2 : c.levels.size();
  o.applicable = chosen.size() >= std::max<std::size_t>(2, needed);
  if (!o.applicable) {
    o.detail =
        fmt::format("needs {} levels, {} run", std::max<std::size_t>(2, needed), chosen.size());
    return o;
  }
  for (const auto& r : chosen) {
    if (r.summary.status != "ok") {
      o.detail = fmt::format("level {} ended {}: {}", r.level, r.summary.status, r.summary.message);
      return o;
    }
  }
  o.value = observed_order(scene, solver, chosen, c.metric);
  o.passed = std::isfinite(o.value) && o.value >= *c.order;
  o.detail = fmt::format("observed order of {} = {:.3f} >= {:.3g} over {} levels", c.metric,
                         o.value, *c.order, chosen.size());
  return o;
}

}  // namespace

double observed_order(const Scene& scene, const std::string& solver,
                      const std::vector<LevelRun>& runs, const std::string& metric) {
  const auto x = abscissae(scene, solver, runs);
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto it = runs[i].summary.metrics.find(metric);
    if (it == runs[i].summary.metrics.end() || !(it->second > 0) || !(x[i] > 0)) continue;
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(it->second));
  }
  if (lx.size() < 2) return NAN;
  const double n = static_cast<double>(lx.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sx += lx[i], sy += ly[i], sxx += lx[i] * lx[i], sxy += lx[i] * ly[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::vector<CheckOutcome> judge_checks(const Scene& scene,
                                       const std::map<std::string, std::vector<LevelRun>>& runs) {
  std::vector<CheckOutcome> out;
  for (const auto& c : scene.checks) {
    for (const auto& [solver, solver_runs] : runs) {
      if (!c.solvers.empty() &&
          std::find(c.solvers.begin(), c.solvers.end(), solver) == c.solvers.end()) {
        continue;
      }
      CheckOutcome o = c.order ? judge_order(scene, c, solver, solver_runs)
                               : judge_bound(c, solver, solver_runs);
      // A check without a solver list applies to the solvers that report its metric.
      if (c.solvers.empty() && !o.applicable) continue;
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace parallax
