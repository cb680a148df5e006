#pragma once
// The phase of the surface row's first Fourier mode in a, unwrapped step by step, and its
// least-squares slope in time: the measured wave frequency behind `phase_speed_error` (both label
// schemes' monitors).
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace parallax::lagrangian {

class PhaseFit {
 public:
  void start(std::complex<double> mode) {
    sums_ = {};
    raw_ = phase_ = std::arg(mode);
  }
  void add(double t, std::complex<double> mode) {
    const double raw = std::arg(mode);
    phase_ += std::remainder(raw - raw_, 2.0 * std::numbers::pi);
    raw_ = raw;
    sums_[0] += 1.0, sums_[1] += t, sums_[2] += phase_, sums_[3] += t * t, sums_[4] += t * phase_;
  }
  // The fitted frequency (the phase of a wave travelling to +x falls as -omega t); NaN with fewer
  // than three samples.
  double omega() const {
    const double n = sums_[0], det = n * sums_[3] - sums_[1] * sums_[1];
    if (n < 3 || !(det > 0)) return NAN;
    return -(n * sums_[4] - sums_[1] * sums_[2]) / det;
  }
  // For checkpoints: the sums (n, t, phi, t^2, t phi), the unwrapped and the last raw phase.
  std::vector<double> sums() const { return {sums_.begin(), sums_.end()}; }
  double phase() const { return phase_; }
  double raw() const { return raw_; }
  void restore(const std::vector<double>& sums, double phase, double raw) {
    for (std::size_t i = 0; i < sums_.size() && i < sums.size(); ++i) sums_[i] = sums[i];
    phase_ = phase, raw_ = raw;
  }

 private:
  std::array<double, 5> sums_{};
  double phase_ = 0, raw_ = 0;
};

}  // namespace parallax::lagrangian
