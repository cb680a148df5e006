// The discrete operators of the MAC grid: adjoint divergence and gradient, an exact projection,
// energy-conserving convection, the viscous stencil, interpolation; on uniform and stretched grids,
// with walls, outflow and periodic sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/parallel.h"
#include "eulerian/advection.h"
#include "eulerian/diagnostics.h"
#include "eulerian/layout.h"
#include "eulerian/projection.h"
#include "eulerian/viscous.h"
#include "tests/eulerian/fixtures.h"

namespace parallax::eulerian {
namespace {

using testing::Box;
using testing::noise;
using testing::scene_from;

const char* closed = "{box: [[0, 0], [1, 2]], left: wall, right: wall, bottom: wall, top: wall}";
const char* open_right =
    "{box: [[0, 0], [2, 1]], left: {inflow: {velocity: 1.0}}, right: outflow, bottom: wall, top: "
    "{wall: {slip: true}}}";
const char* periodic =
    "{box: [[0, 0], [1, 1]], left: periodic, right: periodic, bottom: periodic, top: periodic}";
const char* channel_3d =
    "{box: [[0, 0, 0], [1, 1, 1]], left: periodic, right: periodic, bottom: wall, top: wall, "
    "back: outflow, front: wall}";

long global_index(const Layout& l, int i, int j, int k, int d) {
  return ((static_cast<long>(k) * (l.axis(1).n() + 1) + j) * (l.axis(0).n() + 1) + i) * 3 + d;
}

bool free_face(const Box& b, int d, int i, int j, int k) {
  const IndexBox m = b.layout->momentum_faces(d);
  if (i >= m.lo[0] && i < m.hi[0] && j >= m.lo[1] && j < m.hi[1] && k >= m.lo[2] && k < m.hi[2]) {
    return true;
  }
  const int idx[3] = {i, j, k};
  const Axis& ax = b.layout->axis(d);
  if (!ax.bounded() || (idx[d] != 0 && idx[d] != ax.n())) return false;
  return b.bc->outflow(static_cast<Side>(2 * d + (idx[d] == 0 ? 0 : 1)));
}

// A random velocity on the free faces (zero on the given ones), as a global vector.
VecHandle random_velocity(const Box& b, int salt) {
  VecHandle u;
  PX_PETSC(DMCreateGlobalVector(b.layout->face_dm(), u.out()));
  WriteArray a(u);
  const Strides at(b.layout->owned_faces());
  for (int d = 0; d < b.dim(); ++d) {
    for_each(b.layout->owned_faces(), [&](int i, int j, int k) {
      const bool in = b.layout->domain_faces(d).lo[0] <= i && i < b.layout->domain_faces(d).hi[0] &&
                      b.layout->domain_faces(d).lo[1] <= j && j < b.layout->domain_faces(d).hi[1] &&
                      b.layout->domain_faces(d).lo[2] <= k && k < b.layout->domain_faces(d).hi[2];
      a[at.at(i, j, k) * b.dim() + d] =
          in && free_face(b, d, i, j, k) ? noise(global_index(*b.layout, i, j, k, d), salt) : 0.0;
    });
  }
  return u;
}

VecHandle to_local(DM dm, PetscVec global) {
  VecHandle local;
  PX_PETSC(DMCreateLocalVector(dm, local.out()));
  PX_PETSC(VecZeroEntries(local));
  PX_PETSC(DMGlobalToLocal(dm, global, INSERT_VALUES, local));
  return local;
}

// Projects u (global) in place: M phi = -V D u, u -= G phi. Returns the Poisson iterations.
int project(const Box& b, PoissonSolver& poisson, PetscVec u, double tolerance) {
  const Layout& l = *b.layout;
  VecHandle local = to_local(l.face_dm(), u);
  VecHandle div, rhs, phi;
  PX_PETSC(DMCreateGlobalVector(l.cell_dm(), div.out()));
  rhs = duplicate(div);
  phi = duplicate(div);
  {
    ReadArray ul(local);
    WriteArray dv(div);
    divergence(l, ul.data(), dv.data());
  }
  {
    ReadArray dv(div);
    WriteArray r(rhs);
    const Strides at(l.owned_cells());
    for_each(l.owned_cells(), [&](int i, int j, int k) {
      r[at.at(i, j, k)] = -l.cell_volume(i, j, k) * dv[at.at(i, j, k)];
    });
  }
  const int its = poisson.solve(rhs, phi, tolerance);
  VecHandle phi_local = to_local(l.cell_dm(), phi);
  ReadArray ul(local), pl(phi_local);
  WriteArray out(u);
  correct_velocity(l, *b.bc, ul.data(), pl.data(), 1.0, out.data());
  return its;
}

// max over cells of h |D u| / max |u|.
double relative_divergence(const Box& b, PetscVec u) {
  const Layout& l = *b.layout;
  VecHandle local = to_local(l.face_dm(), u);
  VecHandle div;
  PX_PETSC(DMCreateGlobalVector(l.cell_dm(), div.out()));
  {
    ReadArray ul(local);
    WriteArray dv(div);
    divergence(l, ul.data(), dv.data());
  }
  double umax = 0.0, worst = 0.0;
  PX_PETSC(VecNorm(u, NORM_INFINITY, &umax));
  ReadArray dv(div);
  const Strides at(l.owned_cells());
  for_each(l.owned_cells(), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    double h = INFINITY;
    for (int a = 0; a < l.dim(); ++a) h = std::min(h, l.axis(a).width(idx[a]));
    worst = std::max(worst, h * std::abs(dv[at.at(i, j, k)]));
  });
  return max_all(worst) / umax;
}

void expect_adjoint(const Box& b) {
  const Layout& l = *b.layout;
  VecHandle u = random_velocity(b, 1);
  VecHandle u_local = to_local(l.face_dm(), u);
  VecHandle zero;
  PX_PETSC(DMCreateLocalVector(l.face_dm(), zero.out()));
  PX_PETSC(VecZeroEntries(zero));
  VecHandle p, div;
  PX_PETSC(DMCreateGlobalVector(l.cell_dm(), p.out()));
  div = duplicate(p);
  {
    WriteArray pa(p);
    const Strides at(l.owned_cells());
    for_each(l.owned_cells(), [&](int i, int j, int k) {
      pa[at.at(i, j, k)] = noise(global_index(l, i, j, k, 0), 2);
    });
  }
  VecHandle p_local = to_local(l.cell_dm(), p);
  VecHandle grad = duplicate(u);
  {
    ReadArray ul(u_local), pl(p_local), z(zero);
    WriteArray dv(div), g(grad);
    divergence(l, ul.data(), dv.data());
    correct_velocity(l, *b.bc, z.data(), pl.data(), 1.0, g.data());  // g = -G p
  }
  double lhs = 0.0, rhs = 0.0, scale = 0.0;
  {
    ReadArray dv(div), pa(p);
    const Strides at(l.owned_cells());
    for_each(l.owned_cells(), [&](int i, int j, int k) {
      const double term = l.cell_volume(i, j, k) * dv[at.at(i, j, k)] * pa[at.at(i, j, k)];
      lhs += term;
      scale += std::abs(term);
    });
    ReadArray ua(u), g(grad);
    const Strides f(l.owned_faces());
    for (int d = 0; d < b.dim(); ++d) {
      for_each(l.domain_faces(d), [&](int i, int j, int k) {
        const long n = f.at(i, j, k) * b.dim() + d;
        rhs += l.face_volume(d, i, j, k) * ua[n] * g[n];
      });
    }
  }
  lhs = sum_all(lhs), rhs = sum_all(rhs), scale = sum_all(scale);
  EXPECT_NEAR(lhs, rhs, 1e-13 * scale) << "sum V p D u = -sum V u G p";
}

TEST(EulerianOperators, DivergenceAndGradientAreAdjoint) {
  expect_adjoint(Box(scene_from(closed), {12, 10, 1}, {1.2, 0.7, 0.0}));
  expect_adjoint(Box(scene_from(open_right), {16, 8, 1}, {0.0, 1.5, 0.0}));
  expect_adjoint(Box(scene_from(periodic), {8, 12, 1}));
  expect_adjoint(Box(scene_from(channel_3d), {6, 8, 5}, {0.0, 1.0, 0.5}));
}

void expect_projection(const Box& b, PoissonMethod method) {
  auto poisson = method == PoissonMethod::fft ? make_fft_poisson(*b.layout)
                                              : make_krylov_poisson(*b.layout, *b.bc, method);
  VecHandle u = random_velocity(b, 3);
  EXPECT_GT(relative_divergence(b, u), 0.1);
  project(b, *poisson, u, 1e-13);
  EXPECT_LT(relative_divergence(b, u), 1e-10) << poisson->describe();
}

TEST(EulerianOperators, ProjectionLeavesNoDivergence) {
  expect_projection(Box(scene_from(closed), {32, 48, 1}, {1.5, 1.0, 0.0}),
                    PoissonMethod::multigrid);
  expect_projection(Box(scene_from(closed), {32, 48, 1}, {1.5, 1.0, 0.0}),
                    PoissonMethod::boomeramg);
  expect_projection(Box(scene_from(open_right), {64, 32, 1}), PoissonMethod::multigrid);
  expect_projection(Box(scene_from(periodic), {32, 32, 1}), PoissonMethod::multigrid);
  expect_projection(Box(scene_from(periodic), {32, 32, 1}, {}, true), PoissonMethod::fft);
  expect_projection(Box(scene_from(channel_3d), {16, 16, 16}, {0.0, 1.0, 0.0}),
                    PoissonMethod::multigrid);
}

TEST(EulerianOperators, MultigridAndFftGiveTheSamePressure) {
  const Box b(scene_from(periodic), {64, 64, 1}, {}, true);
  auto mg = make_krylov_poisson(*b.layout, *b.bc, PoissonMethod::multigrid);
  auto fft = make_fft_poisson(*b.layout);
  VecHandle rhs, a, c;
  PX_PETSC(DMCreateGlobalVector(b.layout->cell_dm(), rhs.out()));
  a = duplicate(rhs);
  c = duplicate(rhs);
  {
    WriteArray r(rhs);
    const Strides at(b.layout->owned_cells());
    for_each(b.layout->owned_cells(), [&](int i, int j, int k) {
      r[at.at(i, j, k)] = noise(global_index(*b.layout, i, j, k, 0), 4);
    });
  }
  double mean = 0.0;
  PX_PETSC(VecSum(rhs, &mean));
  PX_PETSC(VecShift(rhs, -mean / b.layout->cell_count()));
  mg->solve(rhs, a, 1e-14);
  EXPECT_EQ(fft->solve(rhs, c, 0.0), 0);
  double amax = 0.0, diff = 0.0;
  PX_PETSC(VecNorm(a, NORM_INFINITY, &amax));
  PX_PETSC(VecAXPY(c, -1.0, a));
  PX_PETSC(VecNorm(c, NORM_INFINITY, &diff));
  EXPECT_LT(diff / amax, 1e-9);
}

// Iterations to reduce a random residual by 1e-10, on grids from 64^2 to 256^2.
TEST(EulerianOperators, MultigridIterationsDoNotGrowWithTheGrid) {
  for (PoissonMethod method :
       {PoissonMethod::multigrid, PoissonMethod::pcmg, PoissonMethod::boomeramg}) {
    std::vector<int> its;
    for (int n : {64, 128, 256}) {
      const Box b(scene_from(closed), {n, 2 * n, 1});
      auto poisson = make_krylov_poisson(*b.layout, *b.bc, method);
      VecHandle rhs, phi;
      PX_PETSC(DMCreateGlobalVector(b.layout->cell_dm(), rhs.out()));
      phi = duplicate(rhs);
      {
        WriteArray r(rhs);
        const Strides at(b.layout->owned_cells());
        for_each(b.layout->owned_cells(), [&](int i, int j, int k) {
          r[at.at(i, j, k)] = noise(global_index(*b.layout, i, j, k, 0), 5);
        });
      }
      double bmax = 0.0;  // the residual's bound: 1e-10 of the largest |b_c| h_c / V_c
      PX_PETSC(VecNorm(rhs, NORM_INFINITY, &bmax));
      its.push_back(poisson->solve(
          rhs, phi, 1e-10 * bmax / b.layout->cell_volume(0, 0, 0) * b.layout->axis(0).width(0)));
      std::printf("  %s %d x %d: %d iterations\n", poisson->describe().c_str(), n, 2 * n,
                  its.back());
    }
    EXPECT_LE(its.back(), its.front() + 2);
  }
}

// Ownership ranges for several ranks keep the multigrid hierarchy as deep as on one rank: DFG 2D-2
// at D/32 (304 x 144 cells) is split 160 + 144 along x (multiples of 2^4, 19 x 9 coarsest cells
// on either rank count), where PETSc's 152 + 152 stops at 38 x 18.
TEST(EulerianLayout, OwnershipKeepsTheMultigridDepth) {
  EXPECT_EQ(halvings(304), 4);  // 304, 152, 76, 38 halve; 19 is odd
  EXPECT_EQ(halvings(144), 4);  // ... 18 halves to 9
  EXPECT_EQ(halvings(12), 1);   // 6 is below 8
  EXPECT_EQ(halvings(7), 0);
  EXPECT_EQ(coarsenable_counts(304, 2, 4), (std::vector<PetscInt>{160, 144}));
  // 144 = 9 x 16 over 2 ranks would be 80 + 64 (11 % above the mean): one level less, 72 + 72.
  EXPECT_EQ(coarsenable_counts(144, 2, 4), (std::vector<PetscInt>{72, 72}));
  for (const PetscInt n : {64, 96, 128, 304, 1024}) {
    for (const PetscInt parts : {2, 3, 4}) {
      const int depth = halvings(n);
      const auto counts = coarsenable_counts(n, parts, depth);
      ASSERT_EQ(counts.size(), static_cast<std::size_t>(parts)) << n << " over " << parts;
      PetscInt sum = 0, most = 0;
      for (const PetscInt c : counts) sum += c, most = std::max(most, c);
      EXPECT_EQ(sum, n);
      EXPECT_LE(static_cast<double>(most * parts), 1.1 * static_cast<double>(n)) << n;
      EXPECT_EQ(counts.back() % 2, 0) << n << " over " << parts;
    }
  }
  // Too few cells to give each rank a block of two: PETSc decides.
  EXPECT_TRUE(coarsenable_counts(9, 4, 0).empty());
}

TEST(EulerianOperators, ConvectionConservesKineticEnergy) {
  for (const char* domain : {closed, periodic}) {
    const bool walls = domain == closed;
    const Box b(
        scene_from(domain), {24, 20, 1},
        walls ? std::array<double, 3>{1.0, 0.5, 0.0} : std::array<double, 3>{0.0, 0.0, 0.0});
    auto poisson = make_krylov_poisson(*b.layout, *b.bc, PoissonMethod::multigrid);
    VecHandle u = random_velocity(b, 6);
    project(b, *poisson, u, 1e-15);
    VecHandle local = to_local(b.layout->face_dm(), u);
    std::vector<double> out(b.layout->owned_faces().size() * b.dim(), 0.0);
    {
      WriteArray ul(local);
      b.bc->fill(ul.data(), 0.0);
      Advection advection(*b.layout);
      advection.add_explicit(ul.data(), 1.0, out.data());  // out = -N(u)
    }
    ReadArray ua(u);
    const Strides f(b.layout->owned_faces());
    double sum = 0.0, scale = 0.0;
    for (int d = 0; d < b.dim(); ++d) {
      for_each(b.layout->momentum_faces(d), [&](int i, int j, int k) {
        const long n = f.at(i, j, k) * b.dim() + d;
        const double term = b.layout->face_volume(d, i, j, k) * ua[n] * out[n];
        sum += term;
        scale += std::abs(term);
      });
    }
    EXPECT_LT(std::abs(sum_all(sum)) / sum_all(scale), 1e-12) << domain;
  }
}

// Fills every positioned entry of a ghosted velocity array with f(d, x).
template <class F>
VecHandle field(const Box& b, F&& f) {
  VecHandle local;
  PX_PETSC(DMCreateLocalVector(b.layout->face_dm(), local.out()));
  WriteArray a(local);
  const Strides at(b.layout->ghost_faces());
  for_each(b.layout->ghost_faces(), [&](int i, int j, int k) {
    for (int d = 0; d < b.dim(); ++d) {
      const int idx[3] = {i, j, k};
      bool positioned = true;
      for (int c = 0; c < b.dim(); ++c) {
        positioned = positioned && idx[c] >= -1 && idx[c] <= b.layout->axis(c).n() + (c == d);
      }
      a[at.at(i, j, k) * b.dim() + d] = positioned ? f(d, b.layout->face_point(d, i, j, k)) : 0.0;
    }
  });
  return local;
}

TEST(EulerianOperators, LaplacianOfAQuadraticIsExactOnUniformCells) {
  const Box b(scene_from(closed), {10, 14, 1});
  VecHandle u = field(b, [](int d, const Vec& x) { return (d + 1.0) * x[0] * x[0] + x[1] * x[1]; });
  Viscous viscous(*b.layout, *b.bc, 1.0, 1e-10);
  std::vector<double> out(b.layout->owned_faces().size() * b.dim(), 0.0);
  {
    ReadArray ua(u);
    viscous.add_laplacian(ua.data(), 1.0, out.data());
  }
  const Strides f(b.layout->owned_faces());
  for (int d = 0; d < b.dim(); ++d) {
    for_each(b.layout->momentum_faces(d), [&](int i, int j, int k) {
      EXPECT_NEAR(out[f.at(i, j, k) * b.dim() + d], 2.0 * (d + 1.0) + 2.0, 1e-9);
    });
  }
}

TEST(EulerianSampling, ReproducesLinearFieldsAndMarksOutsidePoints) {
  const Box b(scene_from(closed), {10, 8, 1}, {0.8, 1.2, 0.0});
  auto linear = [](int d, const Vec& x) { return 0.3 + (d + 1.0) * x[0] - 0.7 * x[1]; };
  VecHandle u = field(b, linear);
  std::vector<Vec> points, out(40);
  for (int p = 0; p < 38; ++p) points.emplace_back(0.5 + 0.5 * noise(p, 7), 1.0 + noise(p, 8), 0.0);
  points.emplace_back(1.5, 0.5, 0.0);
  points.emplace_back(0.0, 2.0, 0.0);
  sample_velocity(*b.layout, u, points, out);
  for (int p = 0; p < 38; ++p) {
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(out[p][d], linear(d, points[p]), 1e-12);
  }
  EXPECT_TRUE(std::isnan(out[38][0]));
  EXPECT_NEAR(out[39][1], linear(1, points[39]), 1e-12);
}

}  // namespace
}  // namespace parallax::eulerian
