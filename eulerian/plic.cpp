#include "eulerian/plic.h"

#include <algorithm>
#include <cmath>

namespace parallax::eulerian::plic {

namespace {

double cube(double x) {
  return x > 0.0 ? x * x * x : 0.0;
}
double square(double x) {
  return x > 0.0 ? x * x : 0.0;
}

// The cube's normal with non-negative components summing to one, sorted (m[0] <= m[1] <= m[2]),
// and the plane constant in those units: x -> 1 - x along each axis of negative m.
struct Canonical {
  double m1, m2, m3, alpha;
  double scale;  // the 1-norm of the original m
  double shift;  // the sum of its negative components
};

Canonical canonical(const Normal& m, double alpha) {
  double a[3], shift = 0.0, sum = 0.0;
  for (int d = 0; d < 3; ++d) {
    a[d] = std::abs(m[d]);
    if (m[d] < 0.0) shift += m[d];
    sum += a[d];
  }
  std::sort(a, a + 3);
  if (sum <= 0.0) return {0.0, 0.0, 1.0, alpha >= 0.0 ? 1.0 : 0.0, 1.0, 0.0};
  return {a[0] / sum, a[1] / sum, a[2] / sum, (alpha - shift) / sum, sum, shift};
}

// The volume below the plane for 0 <= alpha <= 1/2 (the other half by symmetry), by the cases of
// Scardovelli & Zaleski (2000, eqs. 8-12) written without the differences of large terms that
// lose digits when m1 is small: in alpha's range m1 <= alpha < m1 + m2 the inclusion-exclusion
// sum is (3a^2 - 3a m1 + m1^2) / (6 m2 m3) less the corners cut at m2 and m3, each below m1^3.
double lower_volume(const Canonical& c, double a) {
  if (a <= 0.0) return 0.0;
  if (a < c.m1) return a * a * a / (6.0 * c.m1 * c.m2 * c.m3);
  const double m12 = c.m1 + c.m2;
  if (a < m12) {
    double v = (3.0 * a * a - 3.0 * a * c.m1 + c.m1 * c.m1) / (6.0 * c.m2 * c.m3);
    const double corners = cube(a - c.m2) + cube(a - c.m3);
    if (corners > 0.0) v -= corners / (6.0 * c.m1 * c.m2 * c.m3);
    return v;
  }
  return (2.0 * a - m12) / (2.0 * c.m3);
}

double lower_slope(const Canonical& c, double a) {
  if (a < c.m1) return a * a / (2.0 * c.m1 * c.m2 * c.m3);
  const double m12 = c.m1 + c.m2;
  if (a < m12) {
    double s = (2.0 * a - c.m1) / (2.0 * c.m2 * c.m3);
    const double corners = square(a - c.m2) + square(a - c.m3);
    if (corners > 0.0) s -= corners / (2.0 * c.m1 * c.m2 * c.m3);
    return s;
  }
  return 1.0 / c.m3;
}

double canonical_volume(const Canonical& c, double a) {
  if (a <= 0.0) return 0.0;
  if (a >= 1.0) return 1.0;
  return a <= 0.5 ? lower_volume(c, a) : 1.0 - lower_volume(c, 1.0 - a);
}

// alpha in [0, 1/2] with lower_volume = v, for 0 <= v <= 1/2: closed forms in the first and last
// cases, Newton's method kept inside a shrinking bracket in the middle one.
double lower_constant(const Canonical& c, double v) {
  if (v <= 0.0) return 0.0;
  const double m12 = c.m1 + c.m2;
  if (c.m1 > 0.0 && v < c.m1 * c.m1 / (6.0 * c.m2 * c.m3)) {
    return std::cbrt(6.0 * c.m1 * c.m2 * c.m3 * v);
  }
  if (m12 <= c.m3 && v >= m12 / (2.0 * c.m3)) return c.m3 * v + 0.5 * m12;
  double lo = c.m1, hi = std::min(m12, 0.5);
  double a = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double f = lower_volume(c, a) - v;
    if (f == 0.0) return a;
    (f < 0.0 ? lo : hi) = a;
    const double slope = lower_slope(c, a);
    double next = slope > 0.0 ? a - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - a) <= 1e-16 * std::max(1.0, a)) return next;
    a = next;
  }
  return a;
}

}  // namespace

double volume(const Normal& m, double alpha) {
  const Canonical c = canonical(m, alpha);
  return canonical_volume(c, c.alpha);
}

double plane_constant(const Normal& m, double v) {
  const Canonical c = canonical(m, 0.0);
  const double a = v <= 0.5 ? lower_constant(c, v) : 1.0 - lower_constant(c, 1.0 - v);
  return a * c.scale + c.shift;
}

double slab_volume(const Normal& m, double alpha, int axis, double lo, double hi) {
  const double w = hi - lo;
  if (w <= 0.0) return 0.0;
  Normal s = m;
  s[axis] = m[axis] * w;
  return w * volume(s, alpha - m[axis] * lo);
}

}  // namespace parallax::eulerian::plic
