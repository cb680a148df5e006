#include "core/force_series.h"

#include <array>
#include <cmath>

#include "core/nan_max.h"
#include "core/scales.h"

namespace parallax {

namespace {

// The largest of sign * field over t >= from (sign -1: minus the smallest).
double max_of(const std::vector<ForceRecord>& s, double from, double ForceRecord::*field,
              double sign = 1.0) {
  double v = -INFINITY;
  for (const ForceRecord& r : s) {
    if (r.t >= from) v = max_or_nan(v, sign * (r.*field));
  }
  return v;
}

}  // namespace

PeriodicFit fit_periodic(const std::vector<ForceRecord>& s, double from, double ForceRecord::*field,
                         double frequency) {
  PeriodicFit fit;
  fit.frequency = frequency;
  constexpr int n = 2 * PeriodicFit::harmonics + 1;
  // Normal equations of the least-squares fit on the basis 1, cos k w t, sin k w t.
  std::array<std::array<double, n + 1>, n> m{};
  const double w = 2.0 * M_PI * frequency;
  long count = 0;
  for (const ForceRecord& r : s) {
    if (r.t < from) continue;
    std::array<double, n> phi{};
    phi[0] = 1.0;
    for (int k = 1; k <= PeriodicFit::harmonics; ++k) {
      phi[2 * k - 1] = std::cos(k * w * r.t);
      phi[2 * k] = std::sin(k * w * r.t);
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) m[i][j] += phi[i] * phi[j];
      m[i][n] += phi[i] * (r.*field);
    }
    ++count;
  }
  if (count < 4 * n) return fit;
  for (int c = 0; c < n; ++c) {  // Gauss-Jordan with partial pivoting
    int p = c;
    for (int i = c + 1; i < n; ++i) {
      if (std::abs(m[i][c]) > std::abs(m[p][c])) p = i;
    }
    std::swap(m[c], m[p]);
    if (!(std::abs(m[c][c]) > 0.0)) return fit;
    for (int i = 0; i < n; ++i) {
      if (i == c) continue;
      const double f = m[i][c] / m[c][c];
      for (int j = c; j <= n; ++j) m[i][j] -= f * m[c][j];
    }
  }
  for (int i = 0; i < n; ++i) fit.coefficients[i] = m[i][n] / m[i][i];
  fit.valid = true;
  for (const ForceRecord& r : s) {
    if (r.t < from) continue;
    const double e = r.*field - fit(r.t);
    fit.residual += e * e;
  }
  return fit;
}

double PeriodicFit::operator()(double t) const {
  const double w = 2.0 * M_PI * frequency;
  double v = coefficients[0];
  for (int k = 1; k <= harmonics; ++k) {
    v += coefficients[2 * k - 1] * std::cos(k * w * t) + coefficients[2 * k] * std::sin(k * w * t);
  }
  return v;
}

double PeriodicFit::extreme(double sign) const {
  if (!valid) return NAN;
  constexpr int n = 2000;  // points over one period
  double best = -INFINITY;
  for (int i = 0; i < n; ++i) best = std::max(best, sign * (*this)(i / (n * frequency)));
  return sign * best;
}

namespace {

// |a|^2 of the single-frequency fit of the lift's deviation from its mean over t >= from.
double lift_power(const std::vector<ForceRecord>& s, double from, double mean, double f) {
  double c = 0.0, d = 0.0;
  const double w = 2.0 * M_PI * f;
  for (const ForceRecord& r : s) {
    if (r.t < from) continue;
    c += (r.lift - mean) * std::cos(w * r.t);
    d += (r.lift - mean) * std::sin(w * r.t);
  }
  return c * c + d * d;
}

}  // namespace

double shedding_frequency(const Scene& scene, const std::vector<ForceRecord>& s, double from) {
  double mean = 0.0, t0 = INFINITY, t1 = -INFINITY;
  long n = 0;
  for (const ForceRecord& r : s) {
    if (r.t < from) continue;
    mean += r.lift, ++n, t0 = std::min(t0, r.t), t1 = std::max(t1, r.t);
  }
  const double window = t1 - t0, rate = coefficient_velocity(scene) / coefficient_length(scene);
  if (n < 16 || !(window > 0.0)) return NAN;
  mean /= n;
  // The strongest line of the lift between St = 0.05 and 2 (at least two periods in the window),
  // scanned at a tenth of the window's resolution 1/T and refined by golden section.
  const double lo = std::max(0.05 * rate, 2.0 / window), hi = 2.0 * rate, step = 0.1 / window;
  if (!(hi > lo)) return NAN;
  double best = lo, best_power = -1.0;
  for (double f = lo; f <= hi; f += step) {
    const double p = lift_power(s, from, mean, f);
    if (p > best_power) best_power = p, best = f;
  }
  // Refined where the whole harmonic fit leaves the least residual (the single line's power is
  // pulled off the frequency by its own mirror image and the harmonics).
  const auto residual = [&](double f) {
    return fit_periodic(s, from, &ForceRecord::lift, f).residual;
  };
  double a = std::max(lo, best - step), b = std::min(hi, best + step);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 80 && b - a > 1e-10 * best; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (residual(x1) < residual(x2)) {
      b = x2;
    } else {
      a = x1;
    }
  }
  return 0.5 * (a + b);
}

bool steady_scene(const Scene& scene) {
  for (const Boundary& b : scene.domain.sides) {
    if (b.sine_half_period > 0.0) return false;
  }
  return scene.monitor.statistics_from == 0.0;
}

namespace {

// The mean of field over t in [from, to].
double mean_of(const std::vector<ForceRecord>& s, double from, double to,
               double ForceRecord::*field) {
  double sum = 0.0;
  long n = 0;
  for (const ForceRecord& r : s) {
    if (r.t >= from && r.t <= to) sum += r.*field, ++n;
  }
  return n > 0 ? sum / n : NAN;
}

}  // namespace

bool add_force_metrics(const Scene& scene, const std::vector<ForceRecord>& s, Metrics& m) {
  if (s.empty()) return false;
  const ForceRecord& last = s.back();
  const bool steady = steady_scene(scene);
  // A steady scene's values are the means over its last quarter: the steady state, as exact a
  // solver's last step, and the mean of a noisy signal (weakly compressible SPH) rather than one
  // sample of it. Otherwise the values at the end.
  const double t_end = last.t, from_steady = 0.75 * t_end;
  const auto final_value = [&](double ForceRecord::*field) {
    return steady ? mean_of(s, from_steady, t_end, field) : last.*field;
  };
  const double drag = final_value(&ForceRecord::drag);
  const double drag_surface = final_value(&ForceRecord::drag_surface);
  m["drag_coefficient"] = drag;
  m["lift_coefficient"] = final_value(&ForceRecord::lift);
  m["drag_coefficient_surface"] = drag_surface;
  m["lift_coefficient_surface"] = final_value(&ForceRecord::lift_surface);
  m["force_balance_difference"] = std::abs(drag_surface - drag) / std::abs(drag);
  m["pressure_difference"] = final_value(&ForceRecord::pressure_difference);
  if (steady) {
    // How steady: the drift of the drag's mean from the third to the last eighth of the run,
    // and the noise about it (the standard deviation over the last quarter).
    const double a = mean_of(s, 0.75 * t_end, 0.875 * t_end, &ForceRecord::drag);
    const double b = mean_of(s, 0.875 * t_end, t_end, &ForceRecord::drag);
    m["drag_coefficient_change"] = std::abs(b - a) / std::abs(drag);
    double var = 0.0;
    long n = 0;
    for (const ForceRecord& r : s) {
      if (r.t >= from_steady) var += (r.drag - drag) * (r.drag - drag), ++n;
    }
    m["drag_coefficient_noise"] = n > 1 ? std::sqrt(var / (n - 1)) / std::abs(drag) : NAN;
  }
  const double from = scene.monitor.statistics_from;
  bool modulated = false;
  for (const Boundary& b : scene.domain.sides) modulated |= b.sine_half_period > 0.0;
  if (modulated) {
    // A start-up and shut-down: the extremes of the records themselves.
    const double dmax = max_of(s, from, &ForceRecord::drag);
    if (std::isfinite(dmax)) {
      m["drag_coefficient_max"] = dmax;
      m["lift_coefficient_max"] = max_of(s, from, &ForceRecord::lift);
      m["drag_coefficient_min"] = -max_of(s, from, &ForceRecord::drag, -1.0);
      m["lift_coefficient_min"] = -max_of(s, from, &ForceRecord::lift, -1.0);
      m["drag_coefficient_surface_max"] = max_of(s, from, &ForceRecord::drag_surface);
      m["lift_coefficient_surface_max"] = max_of(s, from, &ForceRecord::lift_surface);
    }
  } else if (from > 0.0) {
    // Established shedding: the extremes of each signal's periodic part at the lift's frequency
    // (PeriodicFit), the low ends of the swings with them (their midpoint and amplitude, which
    // the high-precision 2D-2 reference also lists), and the Strouhal number f L / U.
    const double f = shedding_frequency(scene, s, from);
    if (std::isfinite(f)) {
      const auto fit = [&](double ForceRecord::*field) { return fit_periodic(s, from, field, f); };
      const PeriodicFit drag_fit = fit(&ForceRecord::drag), lift_fit = fit(&ForceRecord::lift);
      m["drag_coefficient_max"] = drag_fit.extreme(1.0);
      m["drag_coefficient_min"] = drag_fit.extreme(-1.0);
      m["lift_coefficient_max"] = lift_fit.extreme(1.0);
      m["lift_coefficient_min"] = lift_fit.extreme(-1.0);
      m["drag_coefficient_surface_max"] = fit(&ForceRecord::drag_surface).extreme(1.0);
      m["lift_coefficient_surface_max"] = fit(&ForceRecord::lift_surface).extreme(1.0);
      m["strouhal_number"] = f * coefficient_length(scene) / coefficient_velocity(scene);
    }
  }
  return steady;
}

std::vector<double> flatten(const std::vector<ForceRecord>& series) {
  std::vector<double> flat;
  for (const ForceRecord& r : series) {
    flat.insert(flat.end(),
                {r.t, r.drag, r.lift, r.drag_surface, r.lift_surface, r.pressure_difference});
  }
  return flat;
}

std::vector<ForceRecord> unflatten(std::span<const double> flat) {
  std::vector<ForceRecord> out;
  for (std::size_t k = 0; k + 5 < flat.size(); k += 6) {
    out.push_back({flat[k], flat[k + 1], flat[k + 2], flat[k + 3], flat[k + 4], flat[k + 5]});
  }
  return out;
}

}  // namespace parallax
