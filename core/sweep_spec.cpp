#include "core/sweep_spec.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "core/errors.h"

namespace parallax {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

double number(const std::string& word, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || end != word.c_str() + word.size() || !std::isfinite(v)) {
    throw InputError(
        fmt::format("{}: '{}' is not a number (a range is START:STOP:N[:log])", where, word));
  }
  return v;
}

}  // namespace

std::vector<std::string> sweep_values(const std::string& text, const std::string& where) {
  if (text.find(':') == std::string::npos) {
    std::vector<std::string> values = split(text, ',');
    for (const auto& v : values) {
      if (v.empty()) throw InputError(fmt::format("{}: an empty value in '{}'", where, text));
    }
    return values;
  }
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() != 3 && parts.size() != 4) {
    throw InputError(fmt::format("{}: '{}' is neither a list a,b,c nor a range START:STOP:N[:log]",
                                 where, text));
  }
  const double a = number(parts[0], where), b = number(parts[1], where);
  const std::string& n_text = parts[2];
  if (n_text.empty() || n_text.find_first_not_of("0123456789") != std::string::npos ||
      n_text.size() > 4 || std::stoi(n_text) < 2) {
    throw InputError(
        fmt::format("{}: the N of '{}' is a count of values, at least 2", where, text));
  }
  const int n = std::stoi(n_text);
  const bool log = parts.size() == 4;
  if (log && parts[3] != "log") {
    throw InputError(fmt::format("{}: '{}' ends in '{}', not 'log'", where, text, parts[3]));
  }
  if (log && !(a > 0.0 && b > 0.0)) {
    throw InputError(
        fmt::format("{}: a log range needs START and STOP above 0 ('{}')", where, text));
  }
  std::vector<std::string> values;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    const double v =
        log ? std::exp(std::log(a) + s * (std::log(b) - std::log(a))) : a + s * (b - a);
    values.push_back(fmt::format("{:.6g}", i == n - 1 ? b : v));
  }
  return values;
}

SweepAxis parse_sweep_axis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw InputError(fmt::format(
        "--vary {}: give KEY=a,b,c or KEY=START:STOP:N[:log] (e.g. --vary time.cfl=0.25:2:8)",
        text));
  }
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  axis.values = sweep_values(text.substr(eq + 1), "--vary " + text);
  return axis;
}

std::vector<std::vector<std::string>> sweep_points(const std::vector<SweepAxis>& axes) {
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  std::vector<std::vector<std::string>> points;
  points.reserve(total);
  for (std::size_t k = 0; k < total; ++k) {
    std::vector<std::string> p;
    std::size_t rest = k;
    for (const auto& a : axes) {
      p.push_back(a.values[rest % a.values.size()]);
      rest /= a.values.size();
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace parallax
