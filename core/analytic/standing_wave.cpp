#include "core/analytic/standing_wave.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace parallax {

namespace {

using Complex = std::complex<double>;
constexpr int kTerms = 32;

// Weideman's coefficients a_1 .. a_N: the cosine series of f(theta) = (L^2 + t^2) exp(-t^2),
// t = L tan(theta / 2), on 2M points, M = 2N, L = sqrt(N / sqrt 2).
struct Weideman {
  double l = 0.0;
  std::array<double, kTerms + 1> a{};
  Weideman() {
    const int m = 2 * kTerms;
    l = std::sqrt(kTerms / std::sqrt(2.0));
    for (int n = 1; n <= kTerms; ++n) {
      double sum = 0.0;
      for (int k = -m + 1; k <= m - 1; ++k) {
        const double theta = k * std::numbers::pi / m, t = l * std::tan(0.5 * theta);
        sum += (l * l + t * t) * std::exp(-t * t) * std::cos(n * theta);
      }
      a[n] = sum / (2.0 * m);
    }
  }
};

Complex upper_faddeeva(Complex z) {
  static const Weideman c;
  const Complex i(0.0, 1.0), denominator = c.l - i * z, zz = (c.l + i * z) / denominator;
  Complex p = 0.0;  // sum_{n=1}^N a_n Z^(n-1), by Horner
  for (int n = kTerms; n >= 1; --n) p = p * zz + c.a[n];
  return 2.0 * p / (denominator * denominator) + 1.0 / (std::sqrt(std::numbers::pi) * denominator);
}

}  // namespace

Complex faddeeva(Complex z) {
  if (z.imag() >= 0.0) return upper_faddeeva(z);
  return 2.0 * std::exp(-z * z) - upper_faddeeva(-z);
}

Complex erfc(Complex z) {
  return std::exp(-z * z) * faddeeva(Complex(0.0, 1.0) * z);
}

ViscousStandingWave::ViscousStandingWave(double k, double nu, double rho_lower, double rho_upper,
                                         double g, double sigma)
    : k_(k), nu_(nu) {
  if (!(k > 0.0) || !(nu > 0.0) || !(rho_lower > rho_upper) || rho_upper < 0.0) {
    throw std::invalid_argument(
        "viscous standing wave: needs k > 0, nu > 0 and the heavier fluid below");
  }
  const double sum = rho_lower + rho_upper;
  beta_ = rho_lower * rho_upper / (sum * sum);
  w0_squared_ = ((rho_lower - rho_upper) * g * k + sigma * k * k * k) / sum;
  if (!(w0_squared_ > 0.0)) throw std::invalid_argument("viscous standing wave: w0^2 <= 0");
  const double s = std::sqrt(k * k * nu);  // (k^2 nu)^(1/2)
  // The monic quartic's coefficients c3 z^3 + c2 z^2 + c1 z + c0, its roots the eigenvalues of
  // the companion matrix, polished by Newton's method on the polynomial.
  const double c3 = -4.0 * beta_ * s, c2 = 2.0 * (1.0 - 6.0 * beta_) * s * s,
               c1 = 4.0 * (1.0 - 3.0 * beta_) * s * s * s,
               c0 = (1.0 - 4.0 * beta_) * s * s * s * s + w0_squared_;
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  companion(0, 3) = -c0, companion(1, 3) = -c1, companion(2, 3) = -c2, companion(3, 3) = -c3;
  companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
  const Eigen::Vector4cd eigen = Eigen::EigenSolver<Eigen::Matrix4d>(companion).eigenvalues();
  for (int i = 0; i < 4; ++i) {
    Complex z = eigen[i];
    for (int it = 0; it < 3; ++it) {
      const Complex p = (((z + c3) * z + c2) * z + c1) * z + c0;
      const Complex dp = ((4.0 * z + 3.0 * c3) * z + 2.0 * c2) * z + c1;
      if (std::abs(dp) == 0.0) break;
      z -= p / dp;
    }
    z_[i] = z;
  }
  for (int i = 0; i < 4; ++i) {
    Complex product = 1.0;
    for (int j = 0; j < 4; ++j) {
      if (j != i) product *= z_[j] - z_[i];
    }
    weight_[i] = z_[i] * w0_squared_ / (product * (z_[i] * z_[i] - s * s));
  }
}

double ViscousStandingWave::amplitude(double t) const {
  const double nk2 = nu_ * k_ * k_, q = (1.0 - 4.0 * beta_) * nk2 * nk2;
  double a = 4.0 * q / (8.0 * q + w0_squared_) * std::erfc(std::sqrt(nk2 * t));
  const Complex i(0.0, 1.0);
  Complex sum = 0.0;
  for (int n = 0; n < 4; ++n) {
    sum += weight_[n] * std::exp(-nk2 * t) * faddeeva(i * z_[n] * std::sqrt(t));
  }
  return a + sum.real();
}

}  // namespace parallax
