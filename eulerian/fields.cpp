#include "eulerian/fields.h"

#include <vector>

namespace parallax::eulerian {

namespace {

// (du_b/dx_a - du_a/dx_b) on the edge at the lower corner of cell idx in the (a, b) plane.
double edge_curl(const Layout& layout, const double* u, const Strides& at, int a, int b,
                 const int idx[3]) {
  const int dim = layout.dim();
  const long e = at.at(idx[0], idx[1], idx[2]) * dim;
  const long sa = at.step[a] * dim, sb = at.step[b] * dim;
  return (u[e + b] - u[e - sa + b]) / layout.axis(a).spacing(idx[a]) -
         (u[e + a] - u[e - sb + a]) / layout.axis(b).spacing(idx[b]);
}

// The curl component of the (a, b) plane averaged over the cell's four edges in that plane.
double cell_curl(const Layout& layout, const double* u, const Strides& at, int a, int b, int i,
                 int j, int k) {
  double sum = 0.0;
  for (int m = 0; m < 4; ++m) {
    int idx[3] = {i, j, k};
    idx[a] += m & 1;
    idx[b] += (m >> 1) & 1;
    sum += edge_curl(layout, u, at, a, b, idx);
  }
  return 0.25 * sum;
}

}  // namespace

void write_fields(Output& out, const Layout& layout, PetscVec u_local, PetscVec pressure,
                  double density, PetscVec fraction) {
  const int dim = layout.dim();
  const IndexBox& cells = layout.owned_cells();
  const Strides at(layout.ghost_faces()), owned(cells);
  std::vector<double> velocity(3 * cells.size(), 0.0), p(cells.size()), vorticity(3 * cells.size());
  ReadArray u(u_local), pr(pressure);
  for_each(cells, [&](int i, int j, int k) {
    const long c = owned.at(i, j, k), f = at.at(i, j, k) * dim;
    for (int d = 0; d < dim; ++d) {
      velocity[3 * c + d] = 0.5 * (u[f + d] + u[f + at.step[d] * dim + d]);
    }
    p[c] = density * pr[c];
    if (dim == 2) {
      vorticity[3 * c + 2] = cell_curl(layout, u.data(), at, 0, 1, i, j, k);
    } else {
      vorticity[3 * c + 0] = cell_curl(layout, u.data(), at, 1, 2, i, j, k);
      vorticity[3 * c + 1] = cell_curl(layout, u.data(), at, 2, 0, i, j, k);
      vorticity[3 * c + 2] = cell_curl(layout, u.data(), at, 0, 1, i, j, k);
    }
  });
  std::vector<FieldView> fields = {{"velocity", Centering::cell, 3, velocity},
                                   {"pressure", Centering::cell, 1, p},
                                   {"vorticity", Centering::cell, 3, vorticity}};
  std::vector<double> c;
  if (fraction) {
    ReadArray f(fraction);
    c.assign(f.data(), f.data() + cells.size());
    fields.push_back({"volume_fraction", Centering::cell, 1, c});
  }
  out.cartesian("eulerian", layout.grid(), layout.cell_block(), fields);
}

}  // namespace parallax::eulerian
