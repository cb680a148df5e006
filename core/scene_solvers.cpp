// The scene's reference values, pass/fail checks and per-solver numerics (levels and options).
#include <fmt/format.h>

#include <algorithm>

#include "core/metric_names.h"
#include "core/scene_parse.h"

namespace parallax::scene_parse {

namespace {

std::string metric(const YamlNode& node) {
  const std::string name = node.text();
  if (is_metric_name(name)) return name;
  const std::string near = closest_match(name, metric_names());
  node.fail(fmt::format(
      "unknown metric '{}'{}", name,
      near.empty() ? " (see README, summary.json)" : " (did you mean '" + near + "'?)"));
}

std::vector<std::string> solver_names(const SolverSchemas& schemas) {
  std::vector<std::string> names;
  for (const auto& [name, schema] : schemas) names.push_back(name);
  return names;
}

std::string solver_name(const YamlNode& node, const std::string& name,
                        const SolverSchemas& schemas) {
  if (schemas.count(name)) return name;
  const std::string near = closest_match(name, solver_names(schemas));
  node.fail(fmt::format("unknown solver '{}'{}", name,
                        near.empty()
                            ? fmt::format(" (solvers: {})", fmt::join(solver_names(schemas), ", "))
                            : " (did you mean '" + near + "'?)"));
}

OptionValue option_value(const YamlNode& node, const OptionSpec& spec) {
  switch (spec.kind) {
    case OptionKind::boolean:
      return node.boolean();
    case OptionKind::integer: {
      const long v = node.integer();
      if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
        node.fail(fmt::format("'{}' must be between {} and {}", node.path(),
                              spec.min.value_or(-1e300), spec.max.value_or(1e300)));
      }
      return v;
    }
    case OptionKind::number: {
      const double v = node.number();
      if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
        node.fail(fmt::format("'{}' = {} is out of range [{}, {}]", node.path(), v,
                              spec.min.value_or(-INFINITY), spec.max.value_or(INFINITY)));
      }
      return v;
    }
    case OptionKind::choice:
      return node.choice(spec.choices);
    case OptionKind::text:
      return node.text();
    case OptionKind::numbers:
      return node.numbers();
  }
  return {};
}

Resolution level(const YamlNode& node, const Domain& d) {
  node.only_keys({"cells", "spacing", "dt", "cfl"});
  Resolution r;
  if (node.has("cells") == node.has("spacing")) {
    node.fail("a level gives either 'cells' (per axis) or 'spacing', not both and not neither");
  }
  if (node.has("cells")) {
    const YamlNode cells = node.require("cells");
    r.cells = cells.integers();
    if (static_cast<int>(r.cells.size()) != d.dim) {
      cells.fail(fmt::format("'{}' needs {} counts, one per axis", cells.path(), d.dim));
    }
  } else {
    r.spacing = node.require("spacing").positive();
  }
  if (node.has("dt")) r.dt = node.require("dt").positive();
  if (node.has("cfl")) r.cfl = node.require("cfl").positive();
  return r;
}

SolverBlock solver_block(const YamlNode& node, const Domain& d, const OptionSchema& schema) {
  std::vector<std::string> allowed = {"levels", "quick_levels", "expect"};
  for (const auto& spec : schema) allowed.push_back(spec.key);
  node.only_keys(allowed);
  SolverBlock block;
  std::map<std::string, OptionValue> values;
  for (const auto& spec : schema) {
    const auto given = node.get(spec.key);
    values[spec.key] = given && !given->is_null() ? option_value(*given, spec) : spec.fallback;
  }
  block.options = Options(std::move(values));
  if (const auto levels = node.get("levels")) {
    for (const auto& item : levels->elements()) block.levels.push_back(level(item, d));
  }
  if (node.has("quick_levels")) {
    const YamlNode q = node.require("quick_levels");
    const long n = q.integer();
    if (n < 0 || n > static_cast<long>(block.levels.size())) {
      q.fail(fmt::format(
          "'{}' must be between 0 (not in the quick report) and the number of levels ({})",
          q.path(), block.levels.size()));
    }
    block.quick_levels = static_cast<int>(n);
  }
  if (const auto e = node.get("expect")) block.expect = e->choice({"ok", "unstable"});
  return block;
}

}  // namespace

Reference reference(const YamlNode& node) {
  node.only_keys({"source", "values", "ghia", "dam_break", "velocity", "length"});
  Reference r;
  r.source = node.text_or("source", "");
  if (node.has("velocity")) r.velocity = node.require("velocity").positive();
  if (node.has("length")) r.length = node.require("length").positive();
  if (const auto values = node.get("values")) {
    for (const auto& [name, value] : values->entries()) {
      if (!is_metric_name(name)) {
        const std::string near = closest_match(name, metric_names());
        value.fail(fmt::format("unknown metric '{}' in 'reference.values'{}", name,
                               near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      r.values[name] = value.number();
    }
  }
  if (const auto g = node.get("ghia")) r.ghia = g->choice({"Re100", "Re400", "Re1000"});
  if (const auto db = node.get("dam_break")) {
    r.dam_break = db->choice({"koshizuka_oka", "martin_moyce", "both"});
  }
  return r;
}

std::vector<Check> checks(const YamlNode& node, const SolverSchemas& schemas) {
  std::vector<Check> out;
  for (const auto& item : node.elements()) {
    item.only_keys({"metric", "solver", "solvers", "level", "levels", "below", "above", "order",
                    "about", "open", "kind", "against", "against_level"});
    Check c;
    c.metric = metric(item.require("metric"));
    if (const auto s = item.get("solver")) c.solvers.push_back(solver_name(*s, s->text(), schemas));
    if (const auto s = item.get("solvers")) {
      for (const auto& e : s->elements()) c.solvers.push_back(solver_name(e, e.text(), schemas));
    }
    if (c.solvers.empty()) item.fail("a check names the solver it judges ('solver' or 'solvers')");
    if (const auto k = item.get("kind")) {
      const std::string kind = k->choice({"reference", "cross", "residual", "health", "benchmark"});
      for (int i = 0; i <= static_cast<int>(CheckKind::benchmark); ++i) {
        if (kind == check_kind_name(static_cast<CheckKind>(i))) c.kind = static_cast<CheckKind>(i);
      }
    }
    if (const auto a = item.get("against")) {
      c.against = solver_name(*a, a->text(), schemas);
      if (item.has("kind") && c.kind != CheckKind::cross) {
        item.require("kind").fail("a check with 'against' is of kind 'cross'");
      }
      c.kind = CheckKind::cross;
      if (item.has("order"))
        item.require("order").fail("a cross check takes a bound, not an order");
    } else if (c.kind == CheckKind::cross) {
      item.require("kind").fail("a cross check names the solver it compares with ('against')");
    } else if (c.metric == "velocity_difference_l2" || c.metric == "wake_velocity_difference_l2" ||
               c.metric.starts_with("spectrum_")) {
      item.require("metric").fail(
          fmt::format("{} compares two solvers: the check needs 'against'", c.metric));
    }
    if (const auto l = item.get("against_level")) {
      if (c.against.empty()) l->fail("'against_level' goes with 'against'");
      c.against_level = static_cast<int>(l->integer());
    }
    if (const auto l = item.get("level")) c.levels.push_back(static_cast<int>(l->integer()));
    if (const auto l = item.get("levels")) {
      for (const auto& e : l->elements()) c.levels.push_back(static_cast<int>(e.integer()));
    }
    // A solver against itself: one of its levels against another (a reference's convergence).
    if (std::find(c.solvers.begin(), c.solvers.end(), c.against) != c.solvers.end() &&
        (c.solvers.size() != 1 || !c.against_level || c.levels.empty() ||
         std::find(c.levels.begin(), c.levels.end(), *c.against_level) != c.levels.end())) {
      item.require("against").fail(
          "a cross check compares a solver with another one, or one solver's levels with another "
          "of its levels ('levels' and a different 'against_level')");
    }
    if (item.has("below")) c.below = item.require("below").number();
    if (item.has("above")) c.above = item.require("above").number();
    if (item.has("order")) c.order = item.require("order").positive();
    if (!c.below && !c.above && !c.order) item.fail("a check needs 'below', 'above' or 'order'");
    c.about = item.text_or("about", "");
    c.open = item.text_or("open", "");
    out.push_back(c);
  }
  return out;
}

std::vector<SweepSpec> sweeps(const YamlNode& node, const SolverSchemas& schemas) {
  std::vector<SweepSpec> out;
  for (const auto& item : node.elements()) {
    item.only_keys(
        {"name", "solver", "level", "vary", "set", "beyond_bounds", "time_limit", "about"});
    SweepSpec w;
    w.name = item.require("name").text();
    for (const auto& other : out) {
      if (other.name == w.name) item.require("name").fail("a sweep of this name is listed above");
    }
    const YamlNode solver = item.require("solver");
    w.solver = solver_name(solver, solver.text(), schemas);
    if (const auto l = item.get("level")) w.level = static_cast<int>(l->integer());
    const YamlNode vary = item.require("vary");
    for (const auto& [key, values] : vary.entries()) {
      SweepAxis axis{key, {}};
      if (values.is_sequence()) {
        for (const auto& v : values.elements()) axis.values.push_back(v.text());
        if (axis.values.empty()) values.fail("a swept key needs at least one value");
      } else {
        axis.values = sweep_values(values.text(), values.where());
      }
      w.axes.push_back(axis);
    }
    if (w.axes.empty() || w.axes.size() > 2) {
      vary.fail("a sweep varies one key or two (a map); give them as key: [values] or 'a:b:n'");
    }
    if (const auto set = item.get("set")) {
      for (const auto& [key, value] : set->entries()) w.set.push_back(key + "=" + value.text());
    }
    w.beyond_bounds = item.boolean_or("beyond_bounds", false);
    if (const auto t = item.get("time_limit")) w.time_limit = t->positive();
    w.about = item.text_or("about", "");
    out.push_back(w);
  }
  return out;
}

std::map<std::string, SolverBlock> solvers(const YamlNode& node, const Domain& d,
                                           const SolverSchemas& schemas) {
  std::map<std::string, SolverBlock> out;
  for (const auto& [name, block] : node.entries()) {
    solver_name(block, name, schemas);
    out[name] = solver_block(block, d, schemas.at(name));
  }
  return out;
}

}  // namespace parallax::scene_parse
