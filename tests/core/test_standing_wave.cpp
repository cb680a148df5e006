// Prosperetti's viscous standing wave (core/analytic/standing_wave.h): the complex error function
// against known values, and the amplitude against its limits - at rest with a0 at t = 0, the
// inviscid cos(w0 t) as nu -> 0, the late damping 2 nu k^2 of a weakly viscous free surface
// (Lamb 1932, §348-349).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analytic/standing_wave.h"

namespace parallax {
namespace {

using Complex = std::complex<double>;

TEST(ComplexErfc, MatchesKnownValues) {
  for (double x = -3.0; x <= 5.0; x += 0.125) {
    EXPECT_NEAR(erfc(Complex(x, 0.0)).real(), std::erfc(x), 1e-13 * std::max(1.0, std::erfc(x)))
        << x;
    EXPECT_NEAR(erfc(Complex(x, 0.0)).imag(), 0.0, 1e-13) << x;
  }
  // erfc(iy) = 1 - i erfi(y), erfi(y) = 2 / sqrt(pi) sum y^(2n+1) / (n! (2n+1)).
  for (double y = -2.0; y <= 2.0; y += 0.25) {
    double erfi = 0.0, term = y;
    for (int n = 0; n < 60; ++n) {
      erfi += term / (2 * n + 1);
      term *= y * y / (n + 1);
    }
    erfi *= 2.0 / std::sqrt(std::numbers::pi);
    // Relative to |erfc(iy)| = |1 - i erfi(y)|: w is accurate to 1e-13 of its own size.
    const Complex e = erfc(Complex(0.0, y));
    const double size = std::abs(Complex(1.0, erfi));
    EXPECT_NEAR(e.real(), 1.0, 1e-13 * size) << y;
    EXPECT_NEAR(e.imag(), -erfi, 1e-13 * size) << y;
  }
  // w(1) = exp(-1) + 2i / sqrt(pi) F(1), Dawson's F(1) = 0.5380795069127684 (DLMF 7.5.1).
  const Complex w1 = faddeeva(Complex(1.0, 0.0));
  EXPECT_NEAR(w1.real(), std::exp(-1.0), 1e-13);
  EXPECT_NEAR(w1.imag(), 2.0 / std::sqrt(std::numbers::pi) * 0.5380795069127684, 1e-13);
  // erfc(z) + erfc(-z) = 2 off the axes.
  for (Complex z : {Complex(0.7, 1.3), Complex(-1.1, 0.4), Complex(2.0, -2.5)}) {
    const Complex s = erfc(z) + erfc(-z);
    EXPECT_NEAR(s.real(), 2.0, 1e-12) << z;
    EXPECT_NEAR(s.imag(), 0.0, 1e-12) << z;
  }
}

TEST(ViscousStandingWave, StartsAtRestWithItsAmplitude) {
  const double k = 2.0 * std::numbers::pi;
  for (double nu : {1e-6, 1e-3, 0.05}) {
    for (double rho_upper : {0.0, 1.2, 100.0}) {
      const ViscousStandingWave w(k, nu, 1000.0, rho_upper, 9.81);
      EXPECT_NEAR(w.amplitude(0.0), 1.0, 1e-10) << nu << " " << rho_upper;
      const double dt = 1e-7 / w.frequency();
      EXPECT_NEAR((w.amplitude(dt) - w.amplitude(0.0)) / (dt * w.frequency()), 0.0, 1e-3)
          << nu << " " << rho_upper;
    }
  }
}

TEST(ViscousStandingWave, InviscidLimitIsACosine) {
  const double k = 2.0 * std::numbers::pi;
  const ViscousStandingWave w(k, 1e-10, 1000.0, 1.2, 9.81);
  const double w0 = std::sqrt((1000.0 - 1.2) * 9.81 * k / 1001.2);
  EXPECT_NEAR(w.frequency(), w0, 1e-12 * w0);
  for (double t = 0.0; t <= 10.0 * std::numbers::pi / w0; t += 0.05 / w0) {
    ASSERT_NEAR(w.amplitude(t), std::cos(w0 * t), 1e-4) << t;
  }
}

TEST(ViscousStandingWave, WeakViscosityDampsAtTwiceNuKSquared) {
  // A free surface at eps = nu k^2 / w0 = 1e-4: after the start's boundary layer, the maxima
  // fall as exp(-2 nu k^2 t) to O(eps^(1/2)) (Lamb's normal mode: -2 nu k^2 + O(nu^(3/2))).
  const double k = 2.0 * std::numbers::pi, g = 9.81, w0 = std::sqrt(g * k);
  const double nu = 1e-4 * w0 / (k * k);
  const ViscousStandingWave w(k, nu, 1000.0, 0.0, g);
  const double period = 2.0 * std::numbers::pi / w0;
  // Maxima near t = n T (a(t) at its peaks: within a tiny phase shift of the period's multiples).
  auto peak = [&](int n) {
    double best = -1.0;
    for (double s = -0.02; s <= 0.02; s += 1e-4)
      best = std::max(best, w.amplitude((n + s) * period));
    return best;
  };
  const double rate = std::log(peak(200) / peak(400)) / (200.0 * period);
  std::printf("damping rate / (2 nu k^2) = %.5f\n", rate / (2.0 * nu * k * k));
  EXPECT_NEAR(rate / (2.0 * nu * k * k), 1.0, 0.03);
}

}  // namespace
}  // namespace parallax
