#pragma once
// Velocity sampled on one probe grid at the output times, whatever the solver stores inside: the
// common ground on which bench compares solvers point by point (samples.csv in a run directory).
#include <filesystem>
#include <optional>
#include <vector>

#include "core/scene.h"
#include "core/solver.h"

namespace parallax {

struct Samples {
  std::vector<Vec> points;  // the n x n cell centres of the box
  std::vector<double> times;
  std::vector<std::vector<Vec>> velocity;  // per time, per point (NaN where a solver has no fluid)
};

class SampleRecorder {
 public:
  SampleRecorder(const Scene& scene, int n);  // the n x n cell centres of the box
  explicit SampleRecorder(std::vector<Vec> points);
  void record(const Solver& solver, double t);
  void write(const std::filesystem::path& csv) const;  // rank 0
  const Samples& samples() const { return samples_; }

 private:
  Samples samples_;
};

// The line behind the first body of monitor.forces: from its rear point 2 D downstream through
// its centre along x, 41 points (none without a measured body). Cross checks compare two
// solvers' wakes on it (wake.csv).
std::vector<Vec> wake_line(const Scene& scene);

// What cross checks read from a run directory: samples.csv on the n x n grid, and wake.csv on
// the wake line where the scene measures a body.
class CrossSamples {
 public:
  CrossSamples(const Scene& scene, int n);
  void record(const Solver& solver, double t);
  void write(const std::filesystem::path& dir) const;  // rank 0

 private:
  SampleRecorder grid_;
  std::optional<SampleRecorder> wake_;
};

Samples read_samples(const std::filesystem::path& csv);
// sqrt(sum |a - b|^2 / sum |b|^2) over the points where both are finite, at the time both share
// that is closest to `t`; NaN when they share none.
double relative_l2_difference(const Samples& a, const Samples& b, double t);

}  // namespace parallax
