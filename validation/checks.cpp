#include "validation/checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/metric_names.h"
#include "core/run.h"
#include "core/scales.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"
#include "validation/samples.h"
#include "validation/spectrum.h"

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
    CrossSamples samples(scene, cross_sample_grid);
    options.on_output = [&](const Solver& s, double t) { samples.record(s, t); };
    const RunResult r = run(scene, *solver, options);
    samples.write(r.dir);
    if (const int n = spectrum_grid(scene, *solver); n > 0 && r.summary.status == "ok") {
      write_spectrum(r.dir / "spectrum.csv", energy_spectrum(scene, *solver, n), r.summary.time);
    }
    out.push_back({level, r.summary, r.dir});
  }
  return out;
}

std::string bound_text(const Check& c) {
  if (c.order) return fmt::format(">= {:.3g} (order)", *c.order);
  if (c.below && c.above) return fmt::format("in [{:.6g}, {:.6g}]", *c.above, *c.below);
  return c.below ? fmt::format("<= {:.4g}", *c.below) : fmt::format(">= {:.4g}", *c.above);
}

std::string expected_status(const Scene& scene, const std::string& solver) {
  const SolverBlock* block = scene.solver(solver);
  return block ? block->expect : std::string("ok");
}

CheckOutcome::Verdict CheckOutcome::verdict() const {
  if (!in_plan) return Verdict::not_run;
  if (passed) return Verdict::pass;
  if (broken) return Verdict::fail;
  if (!check.open.empty()) return Verdict::missed_open;
  if (check.kind == CheckKind::benchmark) return Verdict::missed_benchmark;
  return Verdict::fail;
}

const char* CheckOutcome::verdict_text() const {
  switch (verdict()) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "FAIL";
    case Verdict::missed_open:
      return "MISSED (open target)";
    case Verdict::missed_benchmark:
      return "MISSED (benchmark)";
    case Verdict::not_run:
      break;
  }
  return "not run";
}

std::string sample_file(const std::string& metric) {
  if (metric == "velocity_difference_l2") return "samples.csv";
  if (metric == "wake_velocity_difference_l2") return "wake.csv";
  const auto [base, t] = split_spectrum_time(metric);
  if (base == "spectrum_error" || base == "spectrum_departure_wavenumber")
    return std::isnan(t) ? "spectrum.csv" : spectrum_file(t);
  return "";
}

double velocity_difference_l2(const Scene& scene, const std::filesystem::path& a,
                              const std::filesystem::path& b, const std::string& metric) {
  const std::string file = sample_file(metric);
  if (file.empty() || !std::filesystem::exists(a / file) || !std::filesystem::exists(b / file))
    return NAN;
  const Samples sa = read_samples(a / file), sb = read_samples(b / file);
  if (sa.points.size() != sb.points.size()) return NAN;
  const double unit = coefficient_velocity(scene);
  double worst = NAN;
  // The wake: at the last time both records share (the steady state, or the end of the run).
  const bool last_only = metric == "wake_velocity_difference_l2";
  for (std::size_t ka = 0; ka < sa.times.size(); ++ka) {
    const double t = sa.times[ka];
    const auto kb = std::find_if(sb.times.begin(), sb.times.end(), [&](double s) {
      return std::abs(s - t) <= 1e-9 * std::max(1.0, std::abs(t));
    });
    if (kb == sb.times.end()) continue;
    const auto& ub = sb.velocity[static_cast<std::size_t>(kb - sb.times.begin())];
    double sum = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < sa.points.size(); ++i) {
      if (!sa.velocity[ka][i].allFinite() || !ub[i].allFinite()) continue;
      sum += (sa.velocity[ka][i] - ub[i]).squaredNorm();
      ++n;
    }
    if (n == 0) continue;
    const double d = std::sqrt(sum / static_cast<double>(n)) / unit;
    if (last_only) {
      worst = d;  // times ascend: the last shared one wins
    } else if (!(d <= worst)) {
      worst = std::isnan(worst) ? d : std::max(worst, d);
    }
  }
  return worst;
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

bool planned(const RunPlan& plan, const std::string& solver, int level) {
  const auto it = plan.find(solver);
  return it != plan.end() &&
         std::find(it->second.begin(), it->second.end(), level) != it->second.end();
}

// One check of one solver: what it needs from the plan, then the runs, then the verdict.
class Judge {
 public:
  Judge(const Scene& scene, const SceneRuns& runs, const RunPlan& plan)
      : scene_(scene), runs_(runs), plan_(plan) {}

  CheckOutcome operator()(const Check& c, const std::string& solver) const {
    CheckOutcome o;
    o.check = c, o.solver = solver;
    std::vector<int> levels = c.levels;
    if (levels.empty() && plan_.count(solver)) levels = plan_.at(solver);
    for (int level : levels) {
      if (!planned(plan_, solver, level)) {
        o.detail =
            fmt::format("needs level {} of {}, which this run plan leaves out", level, solver);
        return o;
      }
    }
    if (levels.empty()) {
      o.detail = fmt::format("no level of {} in this run plan", solver);
      return o;
    }
    if (c.order && levels.size() < 2) {
      o.detail = fmt::format("an order needs two levels of {}; this run plan has {}", solver,
                             levels.size());
      return o;
    }
    int against_level = -1;
    if (!c.against.empty()) {
      const auto it = plan_.find(c.against);
      if (c.against_level) {
        against_level = *c.against_level;
      } else if (it != plan_.end() && !it->second.empty()) {
        against_level = *std::max_element(it->second.begin(), it->second.end());
      }
      if (against_level < 0 || !planned(plan_, c.against, against_level)) {
        o.detail =
            fmt::format("needs {} level {}, which this run plan leaves out", c.against,
                        against_level < 0 ? std::string("(any)") : std::to_string(against_level));
        return o;
      }
    }
    o.in_plan = true;
    std::vector<LevelRun> chosen;
    for (int level : levels) {
      const LevelRun* r = find(solver, level, o);
      if (!r) return o;
      chosen.push_back(*r);
    }
    const LevelRun* other = c.against.empty() ? nullptr : find(c.against, against_level, o);
    if (!c.against.empty() && !other) return o;
    if (c.order) return order(c, solver, chosen, o);
    return bound(c, chosen, other, o);
  }

 private:
  // The run of a level that ended as the scene expects, else null with the outcome broken.
  const LevelRun* find(const std::string& solver, int level, CheckOutcome& o) const {
    const auto it = runs_.find(solver);
    const LevelRun* r = nullptr;
    if (it != runs_.end()) {
      for (const auto& run : it->second) {
        if (run.level == level) r = &run;
      }
    }
    o.broken = true;
    if (!r) {
      o.detail = fmt::format("{} level {} was not run (no summary)", solver, level);
      return nullptr;
    }
    const std::string expected = expected_status(scene_, solver);
    if (r->summary.status != expected) {
      o.detail = fmt::format("{} level {} ended {} (expected {}): {}", solver, level,
                             r->summary.status, expected, r->summary.message);
      return nullptr;
    }
    o.broken = false;
    return r;
  }

  // The metric of a run, or NaN with the outcome broken and saying why.
  static double metric(const LevelRun& r, const std::string& name, CheckOutcome& o) {
    const auto it = r.summary.metrics.find(name);
    if (it == r.summary.metrics.end() || !std::isfinite(it->second)) {
      o.broken = true;
      o.detail =
          it == r.summary.metrics.end()
              ? fmt::format("{} level {} reports no {}", r.summary.solver, r.level, name)
              : fmt::format("{} level {}: {} = {}", r.summary.solver, r.level, name, it->second);
      return NAN;
    }
    return it->second;
  }

  CheckOutcome& order(const Check& c, const std::string& solver,
                      const std::vector<LevelRun>& chosen, CheckOutcome& o) const {
    if (chosen.size() < 2) {
      o.broken = true;
      o.detail = fmt::format("an order needs two levels, {} run", chosen.size());
      return o;
    }
    for (const auto& r : chosen) {
      if (!(metric(r, c.metric, o) > 0.0)) {
        if (!o.broken) o.detail = fmt::format("{} is not positive at level {}", c.metric, r.level);
        o.broken = true;
        return o;
      }
    }
    o.value = observed_order(scene_, solver, chosen, c.metric);
    o.passed = std::isfinite(o.value) && o.value >= *c.order;
    o.broken = !std::isfinite(o.value);
    o.detail = fmt::format("observed order of {} = {:.3f} >= {:.3g} over {} levels", c.metric,
                           o.value, *c.order, chosen.size());
    return o;
  }

  CheckOutcome& bound(const Check& c, const std::vector<LevelRun>& chosen, const LevelRun* other,
                      CheckOutcome& o) const {
    // How far a value lies on the wrong side of the bounds (a band takes the nearer edge's side).
    auto excess = [&](double v) {
      double e = -INFINITY;
      if (c.below) e = std::max(e, v - *c.below);
      if (c.above) e = std::max(e, *c.above - v);
      return e;
    };
    const bool field = !sample_file(c.metric).empty();
    const double theirs = other && !field ? metric(*other, c.metric, o) : NAN;
    if (o.broken) return o;
    int worst_level = -1;
    for (const auto& r : chosen) {
      double v = NAN;
      if (field) {
        v = c.metric.starts_with("spectrum_")
                ? compare_spectra(c.metric, r.dir, r.summary.resolution.h, other->dir,
                                  other->summary.resolution.h)
                : velocity_difference_l2(scene_, r.dir, other->dir, c.metric);
        if (!std::isfinite(v)) {
          const std::string file = sample_file(c.metric);
          o.broken = true;
          o.detail = fmt::format(
              "{} level {} and {} level {} share no {} ({}, {})", r.summary.solver, r.level,
              other->summary.solver, other->level,
              c.metric.starts_with("spectrum_") ? "comparable spectrum" : "sampled velocity",
              (r.dir / file).string(), (other->dir / file).string());
          return o;
        }
      } else {
        v = metric(r, c.metric, o);
        if (o.broken) return o;
        if (other) v = std::abs(v - theirs) / std::abs(theirs);
      }
      if (!std::isfinite(v)) {
        o.broken = true;
        o.detail = fmt::format("the relative difference of {} is {} (the other solver's is {})",
                               c.metric, v, theirs);
        return o;
      }
      if (worst_level < 0 || excess(v) > excess(o.value)) o.value = v, worst_level = r.level;
    }
    o.passed = (!c.below || o.value <= *c.below) && (!c.above || o.value >= *c.above);
    const std::string what =
        other && !field ? fmt::format("|{0} - {0} of {1} L{2}| / |{1}'s|", c.metric,
                                      other->summary.solver, other->level)
        : other ? fmt::format("{} against {} L{}", c.metric, other->summary.solver, other->level)
                : c.metric;
    o.detail =
        fmt::format("{} = {:.6g} {} (worst: level {})", what, o.value, bound_text(c), worst_level);
    return o;
  }

  const Scene& scene_;
  const SceneRuns& runs_;
  const RunPlan& plan_;
};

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

std::vector<CheckOutcome> judge_checks(const Scene& scene, const SceneRuns& runs,
                                       const RunPlan& plan) {
  const Judge judge(scene, runs, plan);
  std::vector<CheckOutcome> out;
  for (const auto& c : scene.checks) {
    for (const auto& solver : c.solvers) {
      if (plan.count(solver)) out.push_back(judge(c, solver));
    }
  }
  return out;
}

}  // namespace parallax
