#pragma once
// The subcommands of `parallax`; each returns the process exit code (0 ok, 1 bad input, 2 run
// failed or unstable).
#include <CLI/CLI.hpp>

#include <functional>

namespace parallax::app {

using Command = std::function<int()>;

// Each adds its subcommand to the parser and returns what runs it once parsing succeeded.
Command add_run(CLI::App& app);
Command add_info(CLI::App& app);
Command add_bench(CLI::App& app);
Command add_report(CLI::App& app);
Command add_spectra(CLI::App& app);
Command add_sweep(CLI::App& app);

}  // namespace parallax::app
