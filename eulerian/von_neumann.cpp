#include "eulerian/von_neumann.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace parallax::eulerian {

double ab2_cn_amplification(double courant, double cell_reynolds) {
  using C = std::complex<double>;
  constexpr int modes = 2048;
  const double r = std::isfinite(cell_reynolds) ? courant / cell_reynolds : 0.0;
  double worst = 0.0;
  for (int k = 1; k <= modes; ++k) {
    const double theta = M_PI * k / modes;
    const C z(0.0, courant * std::sin(theta));
    const double s = std::sin(0.5 * theta);
    const double d = -4.0 * r * s * s;
    const C a(1.0 - 0.5 * d), b = -(1.0 + 1.5 * z + 0.5 * d), c = 0.5 * z;
    const C root = std::sqrt(b * b - 4.0 * a * c);
    worst = std::max({worst, std::abs((-b + root) / (2.0 * a)), std::abs((-b - root) / (2.0 * a))});
  }
  return worst;
}

double ab2_cn_courant_limit(double cell_reynolds) {
  constexpr double tolerance = 1e-12;  // |G| above 1 by round-off only
  double lo = 0.0, hi = 4.0;
  if (ab2_cn_amplification(hi, cell_reynolds) <= 1.0 + tolerance) return hi;
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (ab2_cn_amplification(mid, cell_reynolds) <= 1.0 + tolerance ? lo : hi) = mid;
  }
  return lo;
}

double ab2_cn_run_limit(double cell_reynolds, double rate_time) {
  constexpr double e_folds = 38.0;  // ln(sqrt(10) / 1e-16)
  const auto growth = [&](double c) {
    return rate_time / c * std::log(ab2_cn_amplification(c, cell_reynolds));
  };
  double lo = ab2_cn_courant_limit(cell_reynolds), hi = 4.0;
  if (lo >= hi || growth(hi) <= e_folds) return hi;
  // The growth over the run rises with C above the strict limit (|G| grows faster than C).
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (growth(mid) <= e_folds ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace parallax::eulerian
