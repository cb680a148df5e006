#include "validation/samples.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "core/errors.h"
#include "core/parallel.h"

namespace parallax {

SampleRecorder::SampleRecorder(const Scene& scene, int n) {
  const Domain& d = scene.domain;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      samples_.points.emplace_back(d.lo[0] + (i + 0.5) * d.length(0) / n,
                                   d.lo[1] + (j + 0.5) * d.length(1) / n, 0.0);
    }
  }
}

SampleRecorder::SampleRecorder(std::vector<Vec> points) {
  samples_.points = std::move(points);
}

std::vector<Vec> wake_line(const Scene& scene) {
  std::vector<Vec> out;
  if (scene.monitor.forces.empty()) return out;
  for (const Body& b : scene.bodies) {
    if (b.name != scene.monitor.forces.front()) continue;
    constexpr int n = 41;
    for (int k = 0; k < n; ++k) {
      Vec x = b.center;
      x[0] += b.radius + 4.0 * b.radius * k / (n - 1);
      out.push_back(x);
    }
  }
  return out;
}

CrossSamples::CrossSamples(const Scene& scene, int n) : grid_(scene, n) {
  std::vector<Vec> wake = wake_line(scene);
  if (!wake.empty()) wake_.emplace(std::move(wake));
}

void CrossSamples::record(const Solver& solver, double t) {
  grid_.record(solver, t);
  if (wake_) wake_->record(solver, t);
}

void CrossSamples::write(const std::filesystem::path& dir) const {
  grid_.write(dir / "samples.csv");
  if (wake_) wake_->write(dir / "wake.csv");
}

void SampleRecorder::record(const Solver& solver, double t) {
  std::vector<Vec> u(samples_.points.size());
  solver.sample_velocity(samples_.points, u);
  samples_.times.push_back(t);
  samples_.velocity.push_back(std::move(u));
}

void SampleRecorder::write(const std::filesystem::path& csv) const {
  if (!is_root()) return;
  std::ofstream out(csv);
  out << "t,x,y,u,v\n";
  for (std::size_t k = 0; k < samples_.times.size(); ++k) {
    for (std::size_t i = 0; i < samples_.points.size(); ++i) {
      const Vec& p = samples_.points[i];
      const Vec& u = samples_.velocity[k][i];
      out << fmt::format("{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n", samples_.times[k], p[0], p[1],
                         u[0], u[1]);
    }
  }
}

Samples read_samples(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string() + ": cannot read samples");
  Samples s;
  std::string line;
  std::getline(in, line);
  std::map<double, std::vector<Vec>> by_time;
  std::vector<double> order;
  while (std::getline(in, line)) {
    double v[5];
    std::stringstream ss(line);
    for (double& x : v) {
      std::string cell;
      std::getline(ss, cell, ',');
      x = std::strtod(cell.c_str(), nullptr);
    }
    if (by_time.find(v[0]) == by_time.end()) order.push_back(v[0]);
    if (order.size() == 1) s.points.emplace_back(v[1], v[2], 0.0);
    by_time[v[0]].emplace_back(v[3], v[4], 0.0);
  }
  for (double t : order) s.times.push_back(t), s.velocity.push_back(by_time[t]);
  return s;
}

namespace {

// The index in `a` and in `b` of the time both share (to 1e-9 relative) that is closest to t.
std::pair<int, int> closest_shared(const std::vector<double>& a, const std::vector<double>& b,
                                   double t) {
  std::pair<int, int> best = {-1, -1};
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (std::abs(a[i] - b[j]) > 1e-9 * std::max(1.0, std::abs(a[i]))) continue;
      if (best.first < 0 || std::abs(a[i] - t) < std::abs(a[best.first] - t))
        best = {static_cast<int>(i), static_cast<int>(j)};
    }
  }
  return best;
}

}  // namespace

double relative_l2_difference(const Samples& a, const Samples& b, double t) {
  const auto [ka, kb] = closest_shared(a.times, b.times, t);
  if (ka < 0 || kb < 0 || a.points.size() != b.points.size()) return NAN;
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const Vec &ua = a.velocity[ka][i], &ub = b.velocity[kb][i];
    if (!ua.allFinite() || !ub.allFinite()) continue;
    diff += (ua - ub).squaredNorm();
    norm += ub.squaredNorm();
  }
  return norm > 0.0 ? std::sqrt(diff / norm) : NAN;
}

}  // namespace parallax
