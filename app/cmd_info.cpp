// parallax info SCENE: the scene's dimensionless groups, the terms each solver would build for it,
// and each solver's stability bounds and cost at its levels, or the refusal `parallax run` gives.
#include <fmt/format.h>

#include <cmath>

#include "app/commands.h"
#include "core/errors.h"
#include "core/run.h"
#include "core/run_header.h"
#include "validation/registry.h"

namespace parallax::app {

namespace {

struct InfoArgs {
  std::string scene;
  std::vector<std::string> overrides;
};

// Prints what the solver would build and, per level, its bounds and cost or the refusal `parallax
// run` would give (core/run.h, run_refusal). Returns whether some level of it would run.
bool print_solver(const Scene& scene, Solver& solver) {
  const Support s = solver.supports(scene);
  if (!s.ok) {
    fmt::print("\n{}: not supported: {}\n", solver.name(), s.reason);
    return false;
  }
  const SolverBlock* block = scene.solver(std::string(solver.name()));
  if (!block || block->levels.empty()) {
    fmt::print("\n{}:\n  no levels in this scene (solvers.{}.levels)\n", solver.name(),
               solver.name());
    return false;
  }
  fmt::print("\n{}:\n", solver.name());
  try {
    fmt::print("  terms built:\n{}", describe_terms(scene, solver));
  } catch (const InputError& e) {
    fmt::print("  terms: not built at level 0: {}\n", e.what());
  }
  bool runs = false;
  for (std::size_t i = 0; i < block->levels.size(); ++i) {
    const Resolution& level = block->levels[i];
    fmt::print("  level {} ({}):\n", i, describe_resolution(level));
    const auto bounds = solver.bounds(scene, level);
    fmt::print("{}", describe_bounds(scene, solver, level));
    if (const auto refusal = run_refusal(scene, solver, static_cast<int>(i))) {
      fmt::print("    run refuses it: {}\n", *refusal);
      continue;
    }
    runs = true;
    double dt = level.dt.value_or(scene.time.dt.value_or(INFINITY));
    for (const auto& b : bounds) dt = std::min(dt, b.dt);
    if (std::isfinite(dt))
      fmt::print("    about {:.0f} steps to t = {:g} s\n", std::ceil(scene.time.end / dt),
                 scene.time.end);
  }
  for (const auto& [key, value] : block->options.all()) {
    fmt::print("  option {} = {}\n", key, to_string(value));
  }
  return runs;
}

int execute(const InfoArgs& a) {
  const Scene scene = load_scene_file(a.scene, a.overrides);
  fmt::print("scene '{}' ({})\n", scene.name, scene.file);
  if (!scene.about.empty()) fmt::print("  {}\n", scene.about);
  fmt::print("  {}D box, initial state {}, end time {:g} s\n", scene.domain.dim,
             initial_name(scene.initial), scene.time.end);
  fmt::print("\ndimensionless groups:\n{}", describe_groups(scene));
  bool any = false;
  for (const auto& name : solver_names()) any |= print_solver(scene, *make_solver(name));
  if (!any) {
    fmt::print(stderr, "{}: `parallax run` would refuse this scene for every solver and level\n",
               scene.file);
  }
  return any ? 0 : 1;
}

}  // namespace

Command add_info(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* info = app.add_subcommand("info",
                                      "Print a scene's dimensionless groups, the terms each "
                                      "solver builds and the stability bounds");
  info->add_option("scene", args->scene, "scene file (YAML)")->required();
  info->add_option("--set", args->overrides, "override a scene key: --set fluid.viscosity=5e-4");
  info->footer(
      "For each solver and level, info prints the refusal `parallax run` would give (by the same "
      "checks: support, level, Courant number, and a fixed time step against the stable step, "
      "for which the solver is started at that level). Exit code 0 when some solver runs some "
      "level, 1 when run would refuse every one (or the scene is malformed).");
  return [args] { return execute(*args); };
}

}  // namespace parallax::app
