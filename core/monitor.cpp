#include "core/monitor.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/io/text_file.h"
#include "core/parallel.h"

namespace parallax {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

// One row in shortest round-trip digits: a restart reads the rows back, and metrics computed from
// them (decay rates, phase speeds) must equal an uninterrupted run's bitwise.
std::string row_text(const std::vector<double>& row) {
  return fmt::format("{}\n", fmt::join(row, ","));
}

}  // namespace

MonitorLog::MonitorLog(std::filesystem::path csv, bool resume, double resume_time)
    : path_(std::move(csv)) {
  if (!resume || !std::filesystem::exists(path_)) return;
  std::ifstream in(path_);
  std::string line;
  if (!std::getline(in, line)) return;
  columns_ = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& cell : split(line)) row.push_back(std::strtod(cell.c_str(), nullptr));
    if (row.size() != columns_.size() || row[0] > resume_time * (1 + 1e-12) + 1e-300) break;
    rows_.push_back(std::move(row));
  }
}

void MonitorLog::open_for_append() {
  if (!is_root()) return;
  // Rewritten once from the kept rows, so that rows past a restart point are dropped: into a
  // temporary file renamed over the old one, never in place, since a run killed during an in-place
  // rewrite (the rows reach the disk a buffer at a time) left only the first few kilobytes, and
  // the next restart lost the rows up to its checkpoint for good.
  std::string text = fmt::format("{}\n", fmt::join(columns_, ","));
  for (const auto& row : rows_) text += row_text(row);
  write_atomically(path_, text);
  out_.open(path_, std::ios::app);
  written_ = rows_.size();
}

Diagnostics MonitorLog::record(const Scene& scene, const Solver& solver, long step, double t,
                               double dt) {
  const Diagnostics d = solver.diagnostics();
  // The same state again (the final sample of a run whose last monitor event fell on its end): one
  // row per step, so that differences in t never hold a zero.
  if (!rows_.empty() && rows_.back()[1] == static_cast<double>(step)) return d;
  std::vector<std::string> names = {"t", "step", "dt", "kinetic_energy"};
  std::vector<double> row = {t, static_cast<double>(step), dt, d.kinetic_energy};
  for (const auto& [name, value] : d.values) names.push_back(name), row.push_back(value);
  if (!scene.monitor.probes.empty()) {
    std::vector<Vec> points, velocities(scene.monitor.probes.size());
    for (const auto& p : scene.monitor.probes) points.push_back(p.point);
    solver.sample_velocity(points, velocities);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (int a = 0; a < scene.domain.dim; ++a) {
        names.push_back(fmt::format("probe_{}_{}", scene.monitor.probes[i].name, "uvw"[a]));
        row.push_back(velocities[i][a]);
      }
    }
  }
  for (const auto& g : scene.monitor.gauges) {
    names.push_back("gauge_" + g.name);
    row.push_back(solver.surface_elevation(g.x).value_or(NAN));
  }
  if (columns_.empty()) columns_ = names;
  if (names != columns_) {
    throw std::logic_error(
        fmt::format("{}: the monitor columns changed during the run", path_.string()));
  }
  rows_.push_back(std::move(row));
  if (!out_.is_open()) open_for_append();
  return d;
}

void MonitorLog::flush() {
  if (!is_root()) return;
  if (!out_.is_open()) {
    if (columns_.empty()) return;
    open_for_append();
  }
  for (; written_ < rows_.size(); ++written_) {
    out_ << row_text(rows_[written_]);
  }
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot write (disk full?)", path_.string()));
}

std::vector<double> MonitorLog::column(const std::string& name) const {
  std::vector<double> out;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c] != name) continue;
    for (const auto& row : rows_) out.push_back(row[c]);
  }
  return out;
}

}  // namespace parallax
