// The volume of fluid (eulerian/plic.h, eulerian/vof.h): the cell geometry against the
// inclusion-exclusion sum over the cube's corners; advection that keeps the liquid's volume to
// round-off and c in [0, 1]; a plane carried exactly; a disc through the reversed single vortex
// (LeVeque 1996; Rider & Kothe 1998) converging; a sphere carried across a periodic 3D box.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "core/parallel.h"
#include "eulerian/plic.h"
#include "eulerian/vof.h"
#include "tests/eulerian/fixtures.h"

namespace parallax::eulerian {
namespace {

using testing::Box;
using testing::scene_from;

// The volume below m . x = alpha in the unit cube, m > 0, by inclusion-exclusion over the corners
// (Scardovelli & Zaleski 2000, eq. 5), in long double: the reference for well-conditioned m.
long double corner_sum(const plic::Normal& m, double alpha, int dim) {
  long double sum = 0.0L, product = 1.0L, factorial = 1.0L;
  for (int a = 0; a < dim; ++a) product *= m[a], factorial *= (a + 1);
  for (int corner = 0; corner < (1 << dim); ++corner) {
    long double x = alpha;
    int bits = 0;
    for (int a = 0; a < dim; ++a) {
      if (corner & (1 << a)) x -= m[a], ++bits;
    }
    if (x > 0.0L) sum += ((bits % 2) ? -1.0L : 1.0L) * std::pow(x, static_cast<long double>(dim));
  }
  return sum / (factorial * product);
}

TEST(Plic, VolumeIsTheCornerSum) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> component(0.05, 1.0), share(-0.1, 1.1);
  for (int dim = 2; dim <= 3; ++dim) {
    for (int n = 0; n < 2000; ++n) {
      plic::Normal m{component(rng), component(rng), dim == 3 ? component(rng) : 0.0};
      const double alpha = share(rng) * (m[0] + m[1] + m[2]);
      const long double ref = std::clamp(corner_sum(m, alpha, dim), 0.0L, 1.0L);
      ASSERT_NEAR(plic::volume(m, alpha), static_cast<double>(ref), 2e-14)
          << dim << "D, m = " << m[0] << ", " << m[1] << ", " << m[2] << ", alpha = " << alpha;
      // A negative component mirrors the cube along its axis: x -> 1 - x.
      plic::Normal flipped = m;
      flipped[1] = -m[1];
      ASSERT_NEAR(plic::volume(flipped, alpha - m[1]), static_cast<double>(ref), 2e-14);
    }
  }
}

TEST(Plic, SmallComponentsLoseNoDigits) {
  // Against the corner sum in long double where m1 = 1e-6 (which loses 1e-19 / 1e-6 there), and
  // against the 2D cell where m1 = 1e-13 (which differs from it by O(m1)).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> component(0.1, 1.0), share(0.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const plic::Normal m{1e-6, component(rng), component(rng)};
    const double alpha = share(rng) * (m[0] + m[1] + m[2]);
    ASSERT_NEAR(plic::volume(m, alpha), static_cast<double>(corner_sum(m, alpha, 3)), 1e-12)
        << "alpha = " << alpha << ", m = " << m[1] << ", " << m[2];
    const plic::Normal tiny{m[1], 1e-13, m[2]}, flat{m[1], 0.0, m[2]};
    ASSERT_NEAR(plic::volume(tiny, alpha), plic::volume(flat, alpha), 1e-12);
  }
}

TEST(Plic, PlaneConstantInvertsTheVolume) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> component(-1.0, 1.0), fraction(0.0, 1.0);
  std::vector<plic::Normal> normals = {{1, 0, 0}, {0, -1, 0}, {0, 0, 2}, {1, 1, 0}, {1, -1e-9, 0}};
  for (int n = 0; n < 3000; ++n) {
    normals.push_back({component(rng), component(rng), n % 2 ? component(rng) : 0.0});
  }
  for (const auto& m : normals) {
    for (double c : {1e-12, 1e-6, 0.01, fraction(rng), 0.5, fraction(rng), 0.99, 1.0 - 1e-9}) {
      const double alpha = plic::plane_constant(m, c);
      ASSERT_NEAR(plic::volume(m, alpha), c, 1e-14)
          << "m = " << m[0] << ", " << m[1] << ", " << m[2] << ", c = " << c;
    }
  }
}

TEST(Plic, SlabsAddUpToTheCell) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> component(-1.0, 1.0), fraction(0.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const plic::Normal m{component(rng), component(rng), component(rng)};
    const double alpha = plic::plane_constant(m, fraction(rng)), t = fraction(rng);
    for (int axis = 0; axis < 3; ++axis) {
      const double whole = plic::slab_volume(m, alpha, axis, 0.0, 1.0);
      ASSERT_NEAR(whole, plic::volume(m, alpha), 1e-15);
      ASSERT_NEAR(
          plic::slab_volume(m, alpha, axis, 0.0, t) + plic::slab_volume(m, alpha, axis, t, 1.0),
          whole, 2e-15);
    }
  }
}

// Face velocities from a stream function psi(x, y, t) by differences along the cell faces: the
// discrete divergence of each cell is zero to round-off, as after the solver's projection.
class StreamFunctionVelocity {
 public:
  explicit StreamFunctionVelocity(const Layout& l) : layout_(l) {
    PX_PETSC(DMCreateLocalVector(l.face_dm(), u_.out()));
  }
  PetscVec at(const std::function<double(double, double)>& psi) {
    WriteArray u(u_);
    const Strides s(layout_.ghost_faces());
    const Axis &x = layout_.axis(0), &y = layout_.axis(1);
    for_each(layout_.ghost_faces(), [&](int i, int j, int k) {
      const long f = s.at(i, j, k) * 2;
      u[f] = (psi(x.face(i), y.face(j + 1)) - psi(x.face(i), y.face(j))) / y.width(j);
      u[f + 1] = -(psi(x.face(i + 1), y.face(j)) - psi(x.face(i), y.face(j))) / x.width(i);
    });
    return u_;
  }

 private:
  const Layout& layout_;
  VecHandle u_;
};

// A uniform velocity on every face (ghosts included).
VecHandle uniform_velocity(const Layout& l, const Vec& velocity) {
  VecHandle u;
  PX_PETSC(DMCreateLocalVector(l.face_dm(), u.out()));
  WriteArray a(u);
  const Strides s(l.ghost_faces());
  for_each(l.ghost_faces(), [&](int i, int j, int k) {
    for (int d = 0; d < l.dim(); ++d) a[s.at(i, j, k) * l.dim() + d] = velocity[d];
  });
  return u;
}

// A disc (sphere in 3D), in a box of unit period along each axis when `periodic`.
std::function<double(const Vec&, const Vec&)> disc(const Vec& centre, double radius, int dim,
                                                   bool periodic = false) {
  return [=](const Vec& lo, const Vec& hi) {
    auto inside = [&](const Vec& x) {
      Vec d = x - centre;
      if (periodic) {
        for (int a = 0; a < dim; ++a) d[a] -= std::round(d[a]);
      }
      return d.norm() - radius;
    };
    return sampled_fraction(inside, lo, hi, dim, dim == 2 ? 9 : 5);
  };
}

VecHandle copy_of(PetscVec v) {
  VecHandle c = duplicate(v);
  PX_PETSC(VecCopy(v, c));
  return c;
}

TEST(VolumeOfFluid, SampledFractionsOfAPlaneAndADisc) {
  // A tilted plane: exact at any depth (the last boxes are cut by the function's own plane).
  auto plane = [](const Vec& x) { return 0.3 * x[0] + x[1] - 0.55; };
  const Vec lo(0.2, 0.4, 0.0), hi(0.3, 0.5, 0.0);
  const double exact = plic::volume({0.03, 0.1, 0.0}, 0.55 - 0.3 * 0.2 - 0.4);
  for (int depth : {0, 3, 6}) {
    EXPECT_NEAR(sampled_fraction(plane, lo, hi, 2, depth), exact, 1e-15) << depth;
  }
  // A disc's area from the cells of a grid: the error falls four times per level of depth.
  auto area = [](int depth) {
    const int n = 16;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const Vec lo(double(i) / n, double(j) / n, 0.0),
            hi(double(i + 1) / n, double(j + 1) / n, 0.0);
        sum += sampled_fraction([](const Vec& x) { return (x - Vec(0.5, 0.5, 0.0)).norm() - 0.3; },
                                lo, hi, 2, depth) /
               (n * n);
      }
    }
    return std::abs(sum / (std::numbers::pi * 0.09) - 1.0);
  };
  const double e2 = area(2), e3 = area(3), e4 = area(4);
  std::printf("disc area error: depth 2 %.2e, 3 %.2e, 4 %.2e\n", e2, e3, e4);
  // Measured 2.49e-4, 5.60e-5, 1.33e-5: second order in the last boxes' width.
  EXPECT_GT(e2 / e3, 3.5);
  EXPECT_GT(e3 / e4, 3.5);
}

TEST(VolumeOfFluid, APlaneMovesExactly) {
  // An interface x = 0.3 + t carried at u = 1 through a periodic box: every cell's c is the
  // exact share of the translated slab, for any fraction of a cell per step.
  Box b(scene_from("{box: [[0, 0], [1, 0.5]], left: periodic, right: periodic, bottom: periodic, "
                   "top: periodic}"),
        {40, 8, 1});
  VolumeOfFluid vof(*b.layout);
  auto slab = [](double from, double to) {
    return [=](const Vec& lo, const Vec& hi) {
      return std::clamp((std::min(hi[0], to) - std::max(lo[0], from)) / (hi[0] - lo[0]), 0.0, 1.0);
    };
  };
  vof.set(slab(0.1, 0.3));
  VecHandle u = uniform_velocity(*b.layout, Vec(1.0, 0.0, 0.0));
  const double dt = 0.37 / 40.0;
  const ReadArray velocity(u);
  for (int n = 0; n < 50; ++n) vof.advect(velocity.data(), dt);
  VolumeOfFluid exact(*b.layout);
  exact.set(slab(0.1 + 50 * dt, 0.3 + 50 * dt));
  EXPECT_LT(vof.distance(exact.fraction()), 1e-14);
}

struct VortexRun {
  double error = 0.0, volume_change = 0.0, lowest = 0.0, highest = 0.0;
};

// LeVeque's single vortex: psi = sin^2(pi x) sin^2(pi y) cos(pi t / T) / pi, a disc of radius
// 0.15 at (0.5, 0.75) stretched into a spiral and brought back at t = T; dt at the scheme's bound,
// the velocity at each step's midpoint.
VortexRun single_vortex(int n, double period) {
  Box b(scene_from("{box: [[0, 0], [1, 1]], left: wall, right: wall, bottom: wall, top: wall}"),
        {n, n, 1});
  VolumeOfFluid vof(*b.layout), start(*b.layout);
  vof.set(disc(Vec(0.5, 0.75, 0.0), 0.15, 2));
  start.set(disc(Vec(0.5, 0.75, 0.0), 0.15, 2));
  StreamFunctionVelocity velocity(*b.layout);
  const double pi = std::numbers::pi, v0 = vof.liquid_volume();
  const int steps = static_cast<int>(std::ceil(period / (0.5 / (2.0 * n))));
  const double dt = period / steps;
  VortexRun run{0.0, 0.0, 1.0, 0.0};
  for (int s = 0; s < steps; ++s) {
    const double t = (s + 0.5) * dt;
    const ReadArray u(velocity.at([&](double x, double y) {
      return std::pow(std::sin(pi * x) * std::sin(pi * y), 2) * std::cos(pi * t / period) / pi;
    }));
    EXPECT_GE(vof.stable_dt(u.data()), dt * (1.0 - 1e-12));
    vof.advect(u.data(), dt);
    const auto r = vof.range();
    run.lowest = std::min(run.lowest, r[0]), run.highest = std::max(run.highest, r[1]);
  }
  run.error = vof.distance(start.fraction());
  run.volume_change = std::abs(vof.liquid_volume() - v0) / v0;
  return run;
}

TEST(VolumeOfFluid, SingleVortexConservesBoundsAndConverges) {
  std::vector<double> errors;
  for (int n : {32, 64, 128}) {
    const VortexRun run = single_vortex(n, 2.0);
    errors.push_back(run.error);
    std::printf("single vortex T = 2, %d^2: E1 = %.3e, volume %.1e, c in [%.1e, 1 + %.1e]\n", n,
                run.error, run.volume_change, run.lowest, run.highest - 1.0);
    EXPECT_LT(run.volume_change, 1e-13) << n;
    EXPECT_GE(run.lowest, -1e-12) << n;
    EXPECT_LE(run.highest, 1.0 + 1e-12) << n;
  }
  // Measured E1 = 3.15e-3, 9.02e-4, 3.14e-4: orders 1.80 and 1.52. Youngs' normal errs by O(h) on
  // a curved line (it does not reproduce a straight one: Pilliod & Puckett 2004), so the order
  // falls from 2 towards 1 as the grid refines; a reconstruction that lost its normals' accuracy
  // would show 1 already here.
  for (int l = 0; l + 1 < 3; ++l) {
    const double order = std::log2(errors[l] / errors[l + 1]);
    std::printf("single vortex T = 2: order %.2f\n", order);
    EXPECT_GT(order, 1.4) << l;
  }
}

TEST(VolumeOfFluid, SphereCrossesAPeriodicBox) {
  Box b(scene_from("{box: [[0, 0, 0], [1, 1, 1]], left: periodic, right: periodic, bottom: "
                   "periodic, top: periodic, back: periodic, front: periodic}"),
        {32, 32, 32});
  VolumeOfFluid vof(*b.layout), start(*b.layout);
  const auto sphere = disc(Vec(0.5, 0.5, 0.5), 0.2, 3);
  vof.set(sphere);
  start.set(sphere);
  const double v0 = vof.liquid_volume();
  EXPECT_NEAR(v0, 4.0 / 3.0 * std::numbers::pi * 0.008, 2e-4);
  VecHandle u = uniform_velocity(*b.layout, Vec(1.0, 0.5, 0.25));
  const int steps = 4 * 32 * 2;  // once across along x, at sum |u| dt / h = 1.75 / 8 < 1/2
  const double dt = 1.0 / steps;
  double lowest = 1.0, highest = 0.0;
  const ReadArray velocity(u);
  for (int s = 0; s < steps; ++s) {
    vof.advect(velocity.data(), dt);
    const auto r = vof.range();
    lowest = std::min(lowest, r[0]), highest = std::max(highest, r[1]);
  }
  // Back at its start in x, half way across in y, a quarter in z.
  VolumeOfFluid moved(*b.layout);
  moved.set(disc(Vec(0.5, 0.0, 0.75), 0.2, 3, true));
  const double error = vof.distance(moved.fraction()) / v0;
  std::printf("sphere, 32^3, 256 steps: volume %.1e, L1 shape error / volume %.3f\n",
              std::abs(vof.liquid_volume() - v0) / v0, error);
  EXPECT_LT(std::abs(vof.liquid_volume() - v0) / v0, 1e-13);
  EXPECT_GE(lowest, -1e-12);
  EXPECT_LE(highest, 1.0 + 1e-12);
  EXPECT_LT(error, 0.1);
}

}  // namespace
}  // namespace parallax::eulerian
