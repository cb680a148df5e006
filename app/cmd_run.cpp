// parallax run SCENE --solver S [--level N] [--out DIR] [--set key=value]... | --restart DIR
#include <fmt/format.h>

#include "app/commands.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/run.h"
#include "validation/registry.h"
#include "validation/run_metrics.h"
#include "validation/samples.h"
#include "validation/spectrum.h"

namespace parallax::app {

namespace {

struct RunArgs {
  std::string scene, solver, out, restart;
  int level = 0;
  std::vector<std::string> overrides;
  bool quiet = false, no_fields = false, force = false, beyond_bounds = false;
  long stop_after = -1;
  int sample_grid = 0;
  int spectrum = 0;
};

int execute(const RunArgs& a) {
  Scene scene;
  std::string solver_name = a.solver;
  int level = a.level;
  std::filesystem::path dir = a.out;
  if (!a.restart.empty()) {
    const RestartInfo info = read_restart_info(a.restart);
    scene = parse_scene(info.scene_text, info.scene_file, a.overrides, solver_schemas());
    scene.file = info.scene_file;
    solver_name = info.solver;
    level = info.level;
    dir = a.restart;
  } else {
    if (a.scene.empty()) throw InputError("parallax run: give a SCENE file (or --restart DIR)");
    if (solver_name.empty())
      throw InputError("parallax run: give --solver (" +
                       fmt::format("{}", fmt::join(solver_names(), ", ")) + ")");
    scene = load_scene_file(a.scene, a.overrides);
  }
  scene.beyond_bounds = a.beyond_bounds;
  auto solver = make_solver(solver_name);
  if (dir.empty()) dir = default_run_dir(scene, solver_name, level);
  RunOptions options;
  options.level = level;
  options.out_dir = dir;
  options.restart = !a.restart.empty();
  options.progress = !a.quiet;
  options.header = !a.quiet;
  options.write_fields = !a.no_fields;
  options.replace_existing = a.force;
  if (a.stop_after >= 0) options.stop_after_steps = a.stop_after;
  options.run_metrics = run_metrics;
  std::unique_ptr<CrossSamples> samples;
  if (a.sample_grid > 0) {
    samples = std::make_unique<CrossSamples>(scene, a.sample_grid);
    options.on_output = [&](const Solver& s, double t) { samples->record(s, t); };
  }
  options.snapshot_times = scene.monitor.spectrum_times;
  options.on_snapshot = [&](const Solver& s, double t) {
    const int n = a.spectrum > 0 ? a.spectrum : spectrum_grid(scene, s);
    const auto csv = dir / spectrum_file(t);
    const ParsevalCheck parseval = write_spectrum(csv, energy_spectrum(scene, s, n), t);
    if (is_root() && !parseval.ok)
      fmt::print(stderr, "warning: {}: {}\n", csv.string(), parseval.message);
  };
  install_signal_handlers();
  const RunResult result = run(scene, *solver, options);
  if (samples) samples->write(result.dir);
  const int spectrum = a.spectrum > 0 ? a.spectrum : spectrum_grid(scene, *solver);
  if (spectrum > 0 && result.summary.status == "ok") {
    const ParsevalCheck parseval =
        write_spectrum(result.dir / "spectrum.csv", energy_spectrum(scene, *solver, spectrum),
                       result.summary.time);
    if (is_root() && !parseval.ok)
      fmt::print(stderr, "warning: spectrum.csv: {}\n", parseval.message);
  }
  if (is_root()) {
    const Summary& s = result.summary;
    fmt::print("{}: {} steps to t = {:.6g} s in {:.3g} s; {}\n", s.status, s.steps, s.time,
               s.wall_seconds, (result.dir / "summary.json").string());
    if (!s.message.empty()) fmt::print(stderr, "{}: {}\n", s.status, s.message);
    for (const auto& [k, v] : s.metrics) fmt::print("  {:<28} {:.6g}\n", k, v);
  }
  return result.exit_code;
}

}  // namespace

Command add_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run",
                                     "Run one solver on a scene; writes fields, monitor.csv, "
                                     "summary.json and a checkpoint to a run directory");
  run->add_option("scene", args->scene, "scene file (YAML)");
  run->add_option("--solver,-s", args->solver, "exact, eulerian, lagrangian, sph or spectral");
  run->add_option("--level,-l", args->level, "index into the scene's levels for this solver")
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.find_first_not_of("0123456789") == std::string::npos && v.size() < 6
                       ? std::string()
                       : "a level is an index 0, 1, 2, ... into the scene's levels for the "
                         "solver (parallax info SCENE lists them), not '" +
                             v + "'";
          },
          "LEVEL", "level index"));
  run->add_option("--out,-o", args->out, "run directory (default runs/<scene>/<solver>-L<level>)");
  run->add_option("--set", args->overrides, "override a scene key: --set fluid.viscosity=5e-4")
      ->allow_extra_args(false);
  run->add_option("--restart", args->restart,
                  "continue the run in this directory from its checkpoint");
  run->add_flag("--force", args->force,
                "replace a run already in the output directory (refused without it)");
  run->add_flag("--beyond-bounds", args->beyond_bounds,
                "take a Courant number or fixed step above the solver's stability bounds instead "
                "of refusing it (to map where the scheme really breaks; see parallax sweep)");
  run->add_flag("--quiet,-q", args->quiet, "no header and no progress line");
  run->add_flag("--no-fields", args->no_fields, "do not write field output");
  run->add_option("--stop-after-steps", args->stop_after,
                  "stop after this many steps, with a checkpoint to continue from (status "
                  "stopped, exit code 0)");
  run->add_option(
         "--sample-grid", args->sample_grid,
         "write samples.csv: the velocity on an N x N grid of the box at every output time "
         "(and wake.csv behind a measured body)")
      ->check(CLI::Range(1, 4096));
  run->add_option(
         "--spectrum", args->spectrum,
         "write spectrum.csv: the kinetic-energy spectrum E(k) of the final state, sampled on an "
         "N x N grid (see parallax spectra)")
      ->check(CLI::Range(4, 8192));
  run->footer(
      "PETSc options follow a lone --: parallax run s.yaml --solver eulerian -- -ksp_monitor");
  return [args] { return execute(*args); };
}

}  // namespace parallax::app
