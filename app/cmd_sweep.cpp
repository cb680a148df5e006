// parallax sweep SCENE --solver S --vary KEY=VALUES [--vary KEY2=VALUES] ...: validation/sweep.h.
#include <fmt/format.h>

#include "app/commands.h"
#include "core/errors.h"
#include "validation/registry.h"
#include "validation/sweep.h"

#include <algorithm>

namespace parallax::app {

namespace {

int report_result(const SweepResult& r) {
  if (r.failures() == 0) return 0;
  fmt::print(stderr, "sweep: {} point{} failed (a crash, a hang, a NaN or no reason):\n",
             r.failures(), r.failures() == 1 ? "" : "s");
  for (const auto& p : r.points) {
    if (p.status == "failed") fmt::print(stderr, "  point {}: {}\n", p.index, p.reason);
  }
  return 2;
}

}  // namespace

Command add_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto vary = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run one solver on a scene over the product of one or two keys' values; writes "
      "sweep.csv and figures (a stability map for two keys, error against cost); an "
      "interrupted sweep continues where it stopped; exit 2 when a point crashed, hung, wrote "
      "a NaN or ended without a reason");
  sweep->add_option("scene", o->scene_file, "scene file (YAML)")->required();
  auto name = std::make_shared<std::string>();
  sweep->add_option("--name", *name,
                    "run the scene's own sweep of this name (its `sweeps:` list), as the report "
                    "does; --vary, --solver, --level, --set and --beyond-bounds come from it");
  sweep->add_option("--solver,-s", o->spec.solver, "the solver to sweep");
  sweep->add_option("--level,-l", o->spec.level, "the scene's level for the solver (default 0)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--vary", *vary,
                    "KEY=a,b,c or KEY=START:STOP:N[:log]; once or twice (the first is the map's "
                    "horizontal axis)");
  sweep->add_option("--set", o->spec.set, "override a scene key at every point");
  sweep->add_option("--repeat", o->repeat, "runs per point; the wall time is their median")
      ->check(CLI::Range(1, 100));
  sweep->add_option("--out,-o", *out, "output directory (default sweeps/<scene>-<solver>)");
  sweep->add_flag("--beyond-bounds", o->spec.beyond_bounds,
                  "run steps above the solver's stability bounds instead of refusing them, to "
                  "map where the scheme really breaks");
  sweep
      ->add_option("--time-limit", o->spec.time_limit,
                   "wall seconds a run may take before it counts as a hang (default 600)")
      ->check(CLI::PositiveNumber);
  sweep->add_flag("--force", o->fresh, "discard the points of an earlier sweep in the directory");
  sweep->add_flag("!--no-figures", o->figures, "skip the figures");
  return [o, vary, out, name] {
    if (!name->empty()) {
      if (!vary->empty() || !o->spec.solver.empty()) {
        throw InputError("parallax sweep --name " + *name +
                         ": the scene's sweep gives the keys and the solver; drop --vary and "
                         "--solver");
      }
      const Scene scene = load_scene_file(o->scene_file);
      const auto found = std::find_if(scene.sweeps.begin(), scene.sweeps.end(),
                                      [&](const SweepSpec& w) { return w.name == *name; });
      if (found == scene.sweeps.end()) {
        std::string names;
        for (const auto& w : scene.sweeps) names += (names.empty() ? "" : ", ") + w.name;
        throw InputError(fmt::format("{}: no sweep named '{}' (the scene lists: {})", o->scene_file,
                                     *name, names.empty() ? "none" : names));
      }
      o->spec = *found;
      o->out = out->empty() ? std::filesystem::path("sweeps") / scene.name / found->name
                            : std::filesystem::path(*out);
      return report_result(run_sweep(*o));
    }
    if (o->spec.solver.empty() || vary->empty()) {
      throw InputError(
          "parallax sweep: give --solver and --vary KEY=VALUES (or --name of a sweep "
          "the scene lists)");
    }
    if (vary->size() > 2) {
      throw InputError("parallax sweep: --vary once or twice (a curve or a map), not " +
                       std::to_string(vary->size()) + " times");
    }
    o->spec.axes.clear();
    for (const auto& v : *vary) o->spec.axes.push_back(parse_sweep_axis(v));
    o->out = out->empty()
                 ? std::filesystem::path("sweeps") /
                       (std::filesystem::path(o->scene_file).stem().string() + "-" + o->spec.solver)
                 : std::filesystem::path(*out);
    return report_result(run_sweep(*o));
  };
}

}  // namespace parallax::app
