#pragma once
// The metric names every solver shares in summary.json (README, "summary.json"). A scene's
// reference values and checks may only name these, so that a typo is caught when the scene is read.
#include <string>
#include <utility>
#include <vector>

namespace parallax {

const std::vector<std::string>& metric_names();
// A name of metric_names(), or a spectrum comparison at a time of monitor.spectrum_times:
// spectrum_error_t<T>, spectrum_departure_wavenumber_t<T> (T a number, as %g writes it).
bool is_metric_name(const std::string& name);
// The base of a spectrum comparison's name without its time suffix (spectrum_error_t9 ->
// spectrum_error), and the time; the name itself and NaN when it has no suffix.
std::pair<std::string, double> split_spectrum_time(const std::string& name);

}  // namespace parallax
