#pragma once
// The force history of one body, as every solver that measures forces records it, and the
// metrics taken from it with the same names in every solver (DFG benchmark, Schäfer & Turek
// 1996): the final coefficients of both measurements and their difference, the pressure
// difference, how steady the drag is, and over t >= monitor.statistics_from the maxima, minima
// and the Strouhal number of the lift.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/solver.h"

namespace parallax {

struct ForceRecord {
  double t = 0.0;
  double drag = 0.0, lift = 0.0;                  // the measurement of record, coefficients
  double drag_surface = 0.0, lift_surface = 0.0;  // the second measurement, coefficients
  double pressure_difference = 0.0;               // p(front) - p(back) on the body, in Pa
};

// A scene whose flow is meant to become steady: no statistics_from, no modulated inflow.
bool steady_scene(const Scene& scene);

// Adds drag_coefficient, lift_coefficient, drag_coefficient_surface, lift_coefficient_surface,
// force_balance_difference, pressure_difference (the means over the last quarter of a steady
// scene's run, else the last values); for a steady scene drag_coefficient_change (the drift of
// the drag's mean between the last two eighths) and drag_coefficient_noise; past
// statistics_from the drag and lift maxima and minima of their periodic parts and the Strouhal
// number (PeriodicFit), and under a modulated inflow the records' own extremes. Returns whether the
// scene is steady: only then is a recirculation length asked for.
bool add_force_metrics(const Scene& scene, const std::vector<ForceRecord>& series, Metrics& m);

// The shedding frequency (Hz): the strongest line of the lift over t >= from between St = 0.05 and
// 2 (a least-squares single-frequency fit scanned and refined); NaN without two periods.
double shedding_frequency(const Scene& scene, const std::vector<ForceRecord>& series, double from);

// A signal's periodic part at a given fundamental frequency: the least-squares fit of a constant
// and `harmonics` harmonics over t >= from. On a clean periodic record its extremes are the
// record's; on a noisy one (weakly compressible SPH: acoustic noise at frequencies unrelated to the
// shedding) they are the periodic signal's, where the raw extremes would be the noise's.
struct PeriodicFit {
  static constexpr int harmonics = 5;
  double frequency = 0.0;
  std::array<double, 2 * harmonics + 1> coefficients{};
  bool valid = false;
  double residual = 0.0;  // sum of squared deviations of the record from the fit
  double operator()(double t) const;
  double extreme(double sign) const;  // sign +1: the maximum over a period, -1: the minimum
};
PeriodicFit fit_periodic(const std::vector<ForceRecord>& series, double from,
                         double ForceRecord::*field, double frequency);

// A history as a flat array (checkpoints) and back.
std::vector<double> flatten(const std::vector<ForceRecord>& series);
std::vector<ForceRecord> unflatten(std::span<const double> flat);

}  // namespace parallax
