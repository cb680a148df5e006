// The variable-coefficient pressure equation M_beta phi = b (poisson.h, make_variable_poisson):
// two layers of beta = 1 / rho, water (1 / 1000) and air (1 / 1.2), meeting on a row of faces.
// The exact solution of -(beta phi')' = f with the flux beta phi' continuous across the interface
// is known; the discrete one, with the harmonic mean of the two cells' beta on the interface's
// faces (the face density the arithmetic mean), converges to it at second order.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/parallel.h"
#include "eulerian/poisson.h"
#include "tests/eulerian/fixtures.h"

namespace parallax::eulerian {
namespace {

using testing::Box;
using testing::scene_from;

constexpr double kWater = 1.0 / 1000.0, kAir = 1.0 / 1.2;

// The flux q = beta phi' = sin^2(pi s) along the layered axis s (zero on both walls) and the
// potential phi(s) = int_0^s q / beta, with Q(s) = int_0^s q.
double flux(double s) {
  return std::pow(std::sin(std::numbers::pi * s), 2);
}
double potential(double s) {
  auto q = [](double x) {
    return 0.5 * x - std::sin(2.0 * std::numbers::pi * x) / (4.0 * std::numbers::pi);
  };
  return s <= 0.5 ? q(s) / kWater : q(0.5) / kWater + (q(s) - q(0.5)) / kAir;
}

// Largest error of phi (means removed) on n x n cells, the layers along `axis` (walls there,
// periodic across); the solver first solved with beta = 1, then given the layers.
double layered_error(int n, int axis) {
  const char* across_y =
      "{box: [[0, 0], [1, 1]], left: periodic, right: periodic, bottom: wall, top: wall}";
  const char* across_x =
      "{box: [[0, 0], [1, 1]], left: wall, right: wall, bottom: periodic, top: periodic}";
  Box b(scene_from(axis == 1 ? across_y : across_x), {n, n, 1});
  const Layout& l = *b.layout;
  auto solver = make_variable_poisson(l, *b.bc);
  VecHandle rhs, phi;
  PX_PETSC(DMCreateGlobalVector(l.cell_dm(), rhs.out()));
  phi = duplicate(rhs);
  const Axis& s = l.axis(axis);
  auto cell_beta = [&](int i) { return s.centre(i) < 0.5 ? kWater : kAir; };
  {
    WriteArray r(rhs);
    const Strides at(l.owned_cells());
    for_each(l.owned_cells(), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const int m = idx[axis];
      r[at.at(i, j, k)] = -(flux(s.face(m + 1)) - flux(s.face(m))) * l.face_area(axis, i, j, k);
    });
  }
  PX_PETSC(VecZeroEntries(phi));
  solver->solve(rhs, phi, 1e-9);  // with beta = 1 first: the operator's values then change
  VecHandle beta;
  PX_PETSC(DMCreateLocalVector(l.face_dm(), beta.out()));
  {
    WriteArray f(beta);
    const Strides at(l.ghost_faces());
    for_each(l.ghost_faces(), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const int m = std::clamp(idx[axis], 0, s.n() - 1);
      for (int d = 0; d < 2; ++d) {
        double value = cell_beta(m);
        if (d == axis && idx[axis] > 0 && idx[axis] < s.n()) {
          value = 2.0 / (1.0 / cell_beta(idx[axis] - 1) + 1.0 / cell_beta(idx[axis]));
        }
        f[at.at(i, j, k) * 2 + d] = value;
      }
    });
  }
  solver->set_coefficient(ReadArray(beta).data());
  PX_PETSC(VecZeroEntries(phi));
  const int iterations = solver->solve(rhs, phi, 1e-10);
  EXPECT_LT(iterations, 60) << n;
  std::printf("%d^2, layers along axis %d: %d CG iterations\n", n, axis, iterations);
  // Both means removed: the solver returns phi with zero mean.
  double exact_mean = 0.0;
  for (int m = 0; m < s.n(); ++m) exact_mean += potential(s.centre(m)) * s.width(m);
  double worst = 0.0;
  {
    ReadArray p(phi);
    const Strides at(l.owned_cells());
    for_each(l.owned_cells(), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const double exact = potential(s.centre(idx[axis])) - exact_mean;
      worst = std::max(worst, std::abs(p[at.at(i, j, k)] - exact));
    });
  }
  return max_all(worst) / (potential(1.0) - potential(0.0));
}

TEST(VariablePoisson, WaterUnderAirConvergesAtSecondOrder) {
  for (int axis = 0; axis < 2; ++axis) {
    const double e32 = layered_error(32, axis), e64 = layered_error(64, axis),
                 e128 = layered_error(128, axis);
    std::printf("layers along axis %d: error / range %.2e, %.2e, %.2e; orders %.2f, %.2f\n", axis,
                e32, e64, e128, std::log2(e32 / e64), std::log2(e64 / e128));
    EXPECT_LT(e128, 1e-4) << axis;
    EXPECT_NEAR(std::log2(e64 / e128), 2.0, 0.1) << axis;
  }
}

}  // namespace
}  // namespace parallax::eulerian
