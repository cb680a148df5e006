#pragma once
// A running maximum that keeps NaN. std::max(worst, x) and std::fmax(worst, x) both return worst
// when x is NaN, so a maximum over a record with one NaN in it would look computed (and a metric
// built from it could pass a check). Metrics accumulate with this instead.
#include <algorithm>
#include <cmath>

namespace parallax {

inline double max_or_nan(double worst, double x) {
  return std::isnan(worst) || std::isnan(x) ? NAN : std::max(worst, x);
}

}  // namespace parallax
