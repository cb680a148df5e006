// parallax spectra RUN... [--time T]: the kinetic-energy spectra of runs made with --spectrum (or
// at a time of the scene's monitor.spectrum_times), overlaid.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/commands.h"
#include "core/errors.h"
#include "core/summary.h"
#include "validation/figures.h"
#include "validation/reference_data.h"
#include "validation/spectrum.h"

namespace parallax::app {

namespace {

// Least-squares slope of log E against log k over the lower half of the resolved shells.
double spectral_slope(const Table& t) {
  const auto k = t.column("k"), e = t.column("E");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < k.size() / 2; ++i) {
    if (!(e[i] > 0)) continue;
    const double x = std::log(k[i]), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  return n >= 2 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : NAN;
}

// The Parseval line that `run --spectrum` wrote into the header (validation/spectrum.h).
std::string parseval_line(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  for (std::string line; std::getline(in, line) && line.starts_with("#");) {
    if (line.find("Parseval") != std::string::npos) return line.substr(2);
  }
  return "Parseval: not recorded (a spectrum.csv written before the run-time check)";
}

int execute(const std::vector<std::string>& runs, const std::string& out, double time) {
  const std::string file = std::isnan(time) ? std::string("spectrum.csv") : spectrum_file(time);
  std::vector<std::string> args = {out, "--file", file};
  for (const auto& run : runs) {
    const auto csv = std::filesystem::path(run) / file;
    if (!std::filesystem::exists(csv)) {
      throw InputError(
          std::isnan(time)
              ? fmt::format("{}: no spectrum.csv (make the run with --spectrum N)", run)
              : fmt::format("{}: no {} (the scene's monitor.spectrum_times did not "
                            "hold t = {:g})",
                            run, file, time));
    }
    const Summary s = read_summary(std::filesystem::path(run) / "summary.json");
    const Table t = read_table(csv);
    double total = 0.0;
    for (double e : t.column("E")) total += e;
    fmt::print(
        "{:<40} {} level {} at t = {:.4g} s: energy {:.5g} m^2/s^2 in {} shells (k > 0), slope "
        "{:.2f}\n  {}\n",
        run, s.solver, s.level, std::isnan(time) ? s.time : time, total, t.rows.size(),
        spectral_slope(t), parseval_line(csv));
    args.push_back(run);
  }
  return draw_figures("spectra_figure.py", args) ? 0 : 2;
}

}  // namespace

Command add_spectra(CLI::App& app) {
  auto runs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("spectra.png");
  auto time = std::make_shared<double>(NAN);
  CLI::App* spectra = app.add_subcommand(
      "spectra", "Overlay the kinetic-energy spectra E(k) of runs made with --spectrum N");
  spectra->add_option("runs", *runs, "run directories")->required();
  spectra->add_option("--out", *out, "figure file (default spectra.png)");
  spectra
      ->add_option("--time", *time,
                   "the spectra taken at this time (monitor.spectrum_times) instead of the "
                   "final state's")
      ->check(CLI::PositiveNumber);
  return [runs, out, time] { return execute(*runs, *out, *time); };
}

}  // namespace parallax::app
