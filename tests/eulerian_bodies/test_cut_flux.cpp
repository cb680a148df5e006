// The cut-cell fluxes of cut_flux.h: on a divergence-free field that vanishes with its gradient on
// a circle (no slip), the cut cells' net flux falls at one order more than the staircase's; the
// face masses make -W^-1 B^T the exact gradient of a linear pressure; the projection built on
// them leaves the divergence the stepper measures at the solve's tolerance, small cells merged or
// not (the DFG 2D-1 scene runs with them: test_bodies.cpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/parallel.h"
#include "eulerian/cut_flux.h"
#include "eulerian/poisson.h"
#include "eulerian/projection.h"
#include "tests/eulerian/fixtures.h"

namespace parallax::eulerian {
namespace {

using testing::Box;
using testing::scene_from;

const Vec centre(0.5 + 0.013, 0.5 - 0.021, 0.0);
constexpr double radius = 0.25;

Box circle_box(int n) {
  const std::string bodies =
      fmt::format("bodies: [{{name: c, circle: {{center: [{}, {}], radius: {}}}}}]\n", centre[0],
                  centre[1], radius);
  return Box(
      scene_from("{box: [[0, 0], [1, 1]], left: wall, right: outflow, bottom: wall, top: wall}",
                 bodies),
      {n, n, 1});
}

// psi = q^2 Y, q = X^2 + Y^2 - R^2 about the centre: u = psi_y, v = -psi_x.
Vec no_slip_field(const Vec& x) {
  const double X = x[0] - centre[0], Y = x[1] - centre[1], q = X * X + Y * Y - radius * radius;
  return Vec(4.0 * q * Y * Y + q * q, -4.0 * q * X * Y, 0.0);
}

struct Residuals {
  double staircase = 0.0, cut = 0.0;  // max over cells of h |net flux| / V
};

Residuals residuals(int n) {
  Box b = circle_box(n);
  const Layout& layout = *b.layout;
  const CutFluxes cut(b.scene.bodies, layout, *b.bc, 0.0);
  VecHandle u, div;
  PX_PETSC(DMCreateLocalVector(layout.face_dm(), u.out()));
  PX_PETSC(DMCreateGlobalVector(layout.cell_dm(), div.out()));
  {
    WriteArray a(u);
    const Strides at(layout.ghost_faces());
    for_each(layout.ghost_faces(), [&](int i, int j, int k) {
      for (int d = 0; d < 2; ++d) {
        // Across a bounded axis the ghosted box's last entry of the other component (index n + 1)
        // lies beyond the ghost cell: it has no position, and the divergence does not read it.
        const int idx[2] = {i, j};
        if (idx[1 - d] > layout.axis(1 - d).n()) {
          a[at.at(i, j, k) * 2 + d] = 0.0;
          continue;
        }
        const Vec x = layout.face_point(d, i, j, k);
        a[at.at(i, j, k) * 2 + d] = (x - centre).norm() < radius ? 0.0 : no_slip_field(x)[d];
      }
    });
  }
  Residuals r;
  const double h = 1.0 / n;
  ReadArray a(u);
  WriteArray dv(div);
  const long cells = layout.owned_cells().size();
  divergence(layout, a.data(), dv.data());
  for (long c = 0; c < cells; ++c) r.staircase = std::max(r.staircase, std::abs(dv[c]) * h);
  cut.add_divergence(a.data(), dv.data());
  for (long c = 0; c < cells; ++c) r.cut = std::max(r.cut, std::abs(dv[c]) * h);
  r.staircase = max_all(r.staircase);
  r.cut = max_all(r.cut);
  return r;
}

TEST(EulerianCutFlux, CutCellNetFluxFallsAtOneOrderMoreThanTheStaircase) {
  Residuals previous;
  for (int n : {32, 64, 128, 256}) {
    const Residuals r = residuals(n);
    if (n > 32) {
      // h |D u|: first order for the staircase (D u = O(1) in the cut cells), second for the
      // cut fluxes; measured ratios 1.9-2.0 and 3.9-4.2 per halving.
      EXPECT_LT(previous.staircase / r.staircase, 2.5) << n;
      EXPECT_GT(previous.cut / r.cut, 3.5) << n;
    }
    EXPECT_LT(r.cut, r.staircase) << n;
    previous = r;
  }
}

// G p = -W^-1 B^T p on every free momentum face is the exact gradient of p = a x + b y.
TEST(EulerianCutFlux, GradientOfALinearPressureIsExact) {
  for (double merge : {0.0, 0.3}) {
    Box b = circle_box(48);
    const Layout& layout = *b.layout;
    const CutFluxes cut(b.scene.bodies, layout, *b.bc, merge);
    VecHandle p, g;
    PX_PETSC(DMCreateGlobalVector(layout.cell_dm(), p.out()));
    PX_PETSC(DMCreateGlobalVector(layout.face_dm(), g.out()));
    PX_PETSC(VecZeroEntries(g));
    const double ax = 0.7, by = -1.3;
    {
      WriteArray a(p);
      const Strides at(layout.owned_cells());
      for_each(layout.owned_cells(), [&](int i, int j, int k) {
        const Vec x = layout.cell_point(i, j, k);
        a[at.at(i, j, k)] = ax * x[0] + by * x[1];
      });
    }
    cut.share_merged(p);  // a merged cell's pressure is its partner's
    cut.add_gradient(p, 1.0, g);
    ReadArray a(g);
    const Strides at(layout.owned_faces());
    double worst = 0.0;
    long checked = 0;
    for (int d = 0; d < 2; ++d) {
      for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
        const Vec x = layout.face_point(d, i, j, k);
        if ((x - centre).norm() < radius) return;  // solid: not an unknown
        // faces that carry a merged cell's flux see its partner's pressure: not linear there
        if (merge > 0.0 && (x - centre).norm() < radius + 2.0 / 48) return;
        worst = std::max(worst, std::abs(a[at.at(i, j, k) * 2 + d] - (d == 0 ? ax : by)));
        ++checked;
      });
    }
    EXPECT_GT(checked, 0);
    EXPECT_LT(worst, 1e-11) << "merge " << merge;
  }
}

// A rough field on the free faces, projected: the divergence (staircase plus the cut faces'
// correction, the right-hand side's operator) of the result is the solve's residual, so the
// right-hand side and the matrix B W^-1 B^T see the same B.
TEST(EulerianCutFlux, ProjectionLeavesNoDivergence) {
  for (double merge : {0.0, 0.3}) {
    Box b = circle_box(48);
    const Layout& layout = *b.layout;
    const CutFluxes cut(b.scene.bodies, layout, *b.bc, merge);
    auto poisson = make_krylov_poisson(layout, *b.bc, cut.poisson_matrix());
    VecHandle u, ul, div, rhs, phi;
    PX_PETSC(DMCreateGlobalVector(layout.face_dm(), u.out()));
    PX_PETSC(DMCreateLocalVector(layout.face_dm(), ul.out()));
    PX_PETSC(DMCreateGlobalVector(layout.cell_dm(), div.out()));
    rhs = duplicate(div);
    phi = duplicate(div);
    PX_PETSC(VecZeroEntries(u));
    PX_PETSC(VecZeroEntries(phi));
    {
      WriteArray a(u);
      const Strides at(layout.owned_faces());
      for (int d = 0; d < 2; ++d) {
        IndexBox free = layout.momentum_faces(d);
        if (d == 0) free.hi[0] = std::min(free.hi[0] + 1, layout.owned_faces().hi[0]);  // outflow
        for_each(free, [&](int i, int j, int k) {
          if ((layout.face_point(d, i, j, k) - centre).norm() < radius) return;
          a[at.at(i, j, k) * 2 + d] = testing::noise((j * 1000L + i) * 2 + d);
        });
      }
    }
    const Strides cells(layout.owned_cells());
    auto divergence_max = [&] {
      PX_PETSC(DMGlobalToLocal(layout.face_dm(), u, INSERT_VALUES, ul));
      ReadArray a(ul);
      WriteArray dv(div);
      divergence(layout, a.data(), dv.data());
      cut.add_divergence(a.data(), dv.data());
      double worst = 0.0;
      for_each(layout.owned_cells(), [&](int i, int j, int k) {
        worst = std::max(worst, std::abs(dv[cells.at(i, j, k)]) / 48.0);
      });
      return max_all(worst);
    };
    const double before = divergence_max();
    {
      ReadArray dv(div);
      WriteArray r(rhs);
      for_each(layout.owned_cells(), [&](int i, int j, int k) {
        r[cells.at(i, j, k)] = -layout.cell_volume(i, j, k) * dv[cells.at(i, j, k)];
      });
    }
    poisson->solve(rhs, phi, 1e-13);
    cut.share_merged(phi);
    cut.correct(phi, 1.0, u);
    const double after = divergence_max();
    EXPECT_GT(before, 1e-2) << "merge " << merge;
    EXPECT_LT(after, 1e-12) << "merge " << merge;
    if (merge > 0.0) {
      EXPECT_GT(cut.merged_cells(), 0);
    }
  }
}

// A closed box (no outflow) is refused with the reason (the pressure level would be fixed by a
// mean the decoupled rows inside the body spoil).
TEST(EulerianCutFlux, RefusesAClosedBox) {
  Box closed(scene_from("{box: [[0, 0], [1, 1]], left: wall, right: wall, bottom: wall, top: wall}",
                        "bodies: [{name: c, circle: {center: [0.5, 0.5], radius: 0.25}}]\n"),
             {32, 32, 1});
  try {
    CutFluxes(closed.scene.bodies, *closed.layout, *closed.bc, 0.3);
    ADD_FAILURE() << "a closed box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outflow"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace parallax::eulerian
