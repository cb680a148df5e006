#include "eulerian/poisson.h"

namespace parallax::eulerian {

MatHandle assemble_poisson(const Layout& layout, const BoundaryConditions& bc) {
  return assemble_poisson(layout, bc, nullptr);
}

namespace {

// M's rows on `dm` into m (zeroed, assembled after); beta, when given, the faces' coefficient in
// the layout's ghosted face array (dof = dim), else 1.
void fill_poisson(Mat m, DM dm, const std::array<Axis, 3>& axes, int dim,
                  const BoundaryConditions& bc, const double* beta, const Strides& faces) {
  for_each(dmda_box(dm, false), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    MatStencil row{k, j, i, 0};
    MatStencil cols[7];
    double values[7];
    int n = 1;
    double diagonal = 0.0;
    for (int a = 0; a < dim; ++a) {
      const Axis& ax = axes[a];
      double area = 1.0;
      for (int b = 0; b < 3; ++b) {
        if (b != a) area *= axes[b].width(idx[b]);
      }
      for (int dir = -1; dir <= 1; dir += 2) {
        const int face = dir > 0 ? idx[a] + 1 : idx[a];
        double coefficient = 1.0;
        if (beta) {
          int f[3] = {i, j, k};
          f[a] = face;
          coefficient = beta[faces.at(f[0], f[1], f[2]) * dim + a];
        }
        if (ax.bounded() && (face == 0 || face == ax.n())) {
          const Side side = static_cast<Side>(2 * a + (dir > 0 ? 1 : 0));
          if (bc.outflow(side)) diagonal += coefficient * area / (0.5 * ax.width(idx[a]));
          continue;
        }
        const double coef = coefficient * area / ax.spacing(face);
        diagonal += coef;
        cols[n] = row;
        (a == 0 ? cols[n].i : a == 1 ? cols[n].j : cols[n].k) += dir;
        values[n++] = -coef;
      }
    }
    cols[0] = row;
    values[0] = diagonal;
    PX_PETSC(MatSetValuesStencil(m, 1, &row, n, cols, values, ADD_VALUES));
  });
  PX_PETSC(MatAssemblyBegin(m, MAT_FINAL_ASSEMBLY));
  PX_PETSC(MatAssemblyEnd(m, MAT_FINAL_ASSEMBLY));
}

std::array<Axis, 3> axes_of(const Layout& layout) {
  return {layout.axis(0), layout.axis(1), layout.axis(2)};
}

}  // namespace

MatHandle assemble_poisson(DM dm, const std::array<Axis, 3>& axes, int dim,
                           const BoundaryConditions& bc) {
  MatHandle m;
  PX_PETSC(DMCreateMatrix(dm, m.out()));
  fill_poisson(m, dm, axes, dim, bc, nullptr, Strides());
  return m;
}

MatHandle assemble_poisson(const Layout& layout, const BoundaryConditions& bc, const double* beta) {
  MatHandle m;
  PX_PETSC(DMCreateMatrix(layout.cell_dm(), m.out()));
  fill_poisson(m, layout.cell_dm(), axes_of(layout), layout.dim(), bc, beta,
               Strides(layout.ghost_faces()));
  return m;
}

void reassemble_poisson(Mat m, const Layout& layout, const BoundaryConditions& bc,
                        const double* beta) {
  PX_PETSC(MatZeroEntries(m));
  fill_poisson(m, layout.cell_dm(), axes_of(layout), layout.dim(), bc, beta,
               Strides(layout.ghost_faces()));
}

}  // namespace parallax::eulerian
