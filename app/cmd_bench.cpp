// parallax bench SCENE... and parallax report: thin wrappers over validation/bench.h, report.h.
#include "app/commands.h"
#include "validation/bench.h"
#include "validation/report.h"

namespace parallax::app {

Command add_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto scenes = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("bench");
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Run every solver that supports the scenes over their levels, repeated; writes "
      "bench.csv, a table and figures (error against wall time, time series); exit 2 when a "
      "run failed or stopped unstable where the scene does not expect it");
  bench->add_option("scenes", *scenes, "scene files")->required();
  bench->add_option("--solvers", o->solvers, "only these solvers")->delimiter(',');
  bench->add_option("--levels", o->levels, "only these level indices")->delimiter(',');
  bench->add_option("--repeat", o->repeat, "runs per level; medians are quoted (default 3)")
      ->check(CLI::Range(1, 100));
  bench->add_option("--out", *out, "output directory (default bench/)");
  bench->add_option("--set", o->overrides, "override a key of every scene");
  bench
      ->add_option("--ranks", o->ranks,
                   "MPI ranks for each run of the eulerian and label solvers, through mpirun "
                   "(default 1; the others run on one)")
      ->check(CLI::Range(1, 4096));
  bench->add_flag("--quick", o->quick, "only each solver's quick levels");
  bench->add_flag("!--no-figures", o->figures, "skip the figures");
  return [o, scenes, out] {
    o->out = *out;
    return run_bench(*scenes, *o);
  };
}

Command add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  auto out = std::make_shared<std::string>("report");
  auto from = std::make_shared<std::string>();
  CLI::App* report = app.add_subcommand(
      "report",
      "Run the validation scenes, judge their checks, write report/index.html and "
      "summary.md; exit 2 when a check fails");
  report->add_flag("--quick", o->quick, "each solver's CI-sized levels only");
  report->add_option("--out", *out, "output directory (default report/)");
  report->add_option("--from", *from, "use the saved runs of an earlier report directory");
  report->add_option("--scenes", o->scenes, "only these scenes (names or files)")->delimiter(',');
  report->add_option("--solvers", o->solvers, "only these solvers")->delimiter(',');
  report->add_flag("!--no-figures", o->figures, "skip the figures");
  return [o, out, from] {
    o->out = *out;
    o->from = *from;
    return run_report(*o);
  };
}

}  // namespace parallax::app
