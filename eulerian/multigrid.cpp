#include "eulerian/multigrid.h"

#include <algorithm>

#include "core/parallel.h"
#include "eulerian/poisson.h"

namespace parallax::eulerian {

namespace {

struct GridInfo {
  PetscInt dim = 2, n[3] = {1, 1, 1}, ranks[3] = {1, 1, 1};
  DMBoundaryType bt[3] = {DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE};
  std::array<std::vector<PetscInt>, 3> counts;
};

GridInfo info(DM dm) {
  GridInfo g;
  PX_PETSC(DMDAGetInfo(dm, &g.dim, &g.n[0], &g.n[1], &g.n[2], &g.ranks[0], &g.ranks[1], &g.ranks[2],
                       nullptr, nullptr, &g.bt[0], &g.bt[1], &g.bt[2], nullptr));
  const PetscInt* l[3] = {nullptr, nullptr, nullptr};
  PX_PETSC(DMDAGetOwnershipRanges(dm, &l[0], &l[1], &l[2]));
  for (int a = 0; a < g.dim; ++a) g.counts[a].assign(l[a], l[a] + g.ranks[a]);
  return g;
}

// Halving keeps at least 4 cells per axis and every rank's range whole.
bool can_halve(const GridInfo& g) {
  for (int a = 0; a < g.dim; ++a) {
    if (!halvable(g.n[a])) return false;
    for (PetscInt c : g.counts[a]) {
      if (c % 2 != 0) return false;
    }
  }
  return true;
}

DmHandle halve(const GridInfo& g) {
  GridInfo c = g;
  for (int a = 0; a < g.dim; ++a) {
    c.n[a] = g.n[a] / 2;
    for (auto& count : c.counts[a]) count /= 2;
  }
  DmHandle dm;
  if (g.dim == 2) {
    PX_PETSC(DMDACreate2d(world(), c.bt[0], c.bt[1], DMDA_STENCIL_BOX, c.n[0], c.n[1], c.ranks[0],
                          c.ranks[1], 1, 1, c.counts[0].data(), c.counts[1].data(), dm.out()));
  } else {
    PX_PETSC(DMDACreate3d(world(), c.bt[0], c.bt[1], c.bt[2], DMDA_STENCIL_BOX, c.n[0], c.n[1],
                          c.n[2], c.ranks[0], c.ranks[1], c.ranks[2], 1, 1, c.counts[0].data(),
                          c.counts[1].data(), c.counts[2].data(), dm.out()));
  }
  PX_PETSC(DMSetUp(dm));
  return dm;
}

}  // namespace

MatHandle prolongation(DM coarse, DM fine, const Layout& layout, const BoundaryConditions& bc) {
  const int dim = layout.dim();
  const GridInfo c = info(coarse);
  const IndexBox fine_owned = dmda_box(fine, false), coarse_owned = dmda_box(coarse, false);
  const Strides fine_at(dmda_box(fine, true)), coarse_at(dmda_box(coarse, true));
  MatHandle p;
  const int width = 1 << dim;
  PX_PETSC(MatCreateAIJ(world(), fine_owned.size(), coarse_owned.size(), PETSC_DETERMINE,
                        PETSC_DETERMINE, width, nullptr, width, nullptr, p.out()));
  ISLocalToGlobalMapping lf, lc;
  PX_PETSC(DMGetLocalToGlobalMapping(fine, &lf));
  PX_PETSC(DMGetLocalToGlobalMapping(coarse, &lc));
  PX_PETSC(MatSetLocalToGlobalMapping(p, lf, lc));
  for_each(fine_owned, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    int at[3][2] = {{i, i}, {j, j}, {k, k}};
    double w[3][2] = {{1.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}};
    for (int a = 0; a < dim; ++a) {
      const int near = idx[a] / 2, far = idx[a] % 2 == 0 ? near - 1 : near + 1;
      at[a][0] = near;
      at[a][1] = far;
      w[a][0] = 0.75;
      w[a][1] = 0.25;
      if (layout.axis(a).bounded() && (far < 0 || far >= c.n[a])) {
        const Side side = static_cast<Side>(2 * a + (far < 0 ? 0 : 1));
        at[a][1] = near;
        w[a][1] = bc.outflow(side) ? -0.25 : 0.25;
      }
    }
    PetscInt row = fine_at.at(i, j, k), cols[8];
    double values[8];
    for (int m = 0; m < width; ++m) {
      int ci[3] = {at[0][0], at[1][0], at[2][0]};
      double v = 1.0;
      for (int a = 0; a < dim; ++a) {
        const int bit = (m >> a) & 1;
        ci[a] = at[a][bit];
        v *= w[a][bit];
      }
      cols[m] = coarse_at.at(ci[0], ci[1], ci[2]);
      values[m] = v;
    }
    PX_PETSC(MatSetValuesLocal(p, 1, &row, width, cols, values, ADD_VALUES));
  });
  PX_PETSC(MatAssemblyBegin(p, MAT_FINAL_ASSEMBLY));
  PX_PETSC(MatAssemblyEnd(p, MAT_FINAL_ASSEMBLY));
  return p;
}

namespace {

std::array<Axis, 3> coarsen(const std::array<Axis, 3>& fine, int dim) {
  std::array<Axis, 3> coarse = fine;
  for (int a = 0; a < dim; ++a) {
    std::vector<double> faces;
    for (int i = 0; i <= fine[a].n(); i += 2) faces.push_back(fine[a].face(i));
    coarse[a] = Axis(faces, fine[a].periodic(), true);
  }
  return coarse;
}

}  // namespace

void configure_coarse_solve(KSP ksp, long cells, bool singular) {
  PX_PETSC(KSPSetType(ksp, KSPPREONLY));
  PC pc;
  PX_PETSC(KSPGetPC(ksp, &pc));
  if (cells <= 2048) {
    PX_PETSC(PCSetType(pc, PCSVD));
    return;
  }
  PX_PETSC(PCSetType(pc, PCREDUNDANT));
  KSP inner;
  PC lu;
  PX_PETSC(PCRedundantGetKSP(pc, &inner));
  PX_PETSC(KSPGetPC(inner, &lu));
  PX_PETSC(PCSetType(lu, PCLU));
  if (singular) PX_PETSC(PCFactorSetShiftType(lu, MAT_SHIFT_NONZERO));
}

std::vector<CoarseGrid> coarse_grids(const Layout& layout) {
  std::vector<CoarseGrid> out;
  std::array<Axis, 3> axes = {layout.axis(0), layout.axis(1), layout.axis(2)};
  GridInfo g = info(layout.cell_dm());
  while (can_halve(g)) {
    CoarseGrid c;
    c.dm = halve(g);
    axes = coarsen(axes, layout.dim());
    c.axes = axes;
    g = info(c.dm);
    c.cells = g.n[0] * g.n[1] * g.n[2];
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace parallax::eulerian
