#include "eulerian/projection.h"

namespace parallax::eulerian {

void divergence(const Layout& layout, const double* u, double* div) {
  const int dim = layout.dim();
  const Strides faces(layout.ghost_faces()), cells(layout.owned_cells());
  const IndexBox& box = layout.owned_cells();
  for_each(box, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const long f = faces.at(i, j, k) * dim;
    double sum = 0.0;
    for (int a = 0; a < dim; ++a) {
      sum += (u[f + faces.step[a] * dim + a] - u[f + a]) / layout.axis(a).width(idx[a]);
    }
    div[cells.at(i, j, k)] = sum;
  });
}

void add_gradient(const Layout& layout, const double* p, double scale, double* out,
                  const double* beta) {
  const int dim = layout.dim();
  const Strides cells(layout.ghost_cells()), faces(layout.owned_faces()),
      local(layout.ghost_faces());
  for (int d = 0; d < dim; ++d) {
    const Axis& ax = layout.axis(d);
    for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const long c = cells.at(i, j, k);
      const double b = beta ? beta[local.at(i, j, k) * dim + d] : 1.0;
      out[faces.at(i, j, k) * dim + d] +=
          scale * b * (p[c] - p[c - cells.step[d]]) / ax.spacing(idx[d]);
    });
  }
}

namespace {

// dt G phi on the outflow faces of side s, where phi = 0 half a cell beyond the last centre.
void correct_outflow(const Layout& layout, Side s, const double* phi, double dt, double* u_out,
                     const double* beta) {
  const int dim = layout.dim(), a = side_axis(s);
  const Axis& ax = layout.axis(a);
  const bool upper = side_is_upper(s);
  IndexBox range = layout.domain_faces(a);
  const int face = upper ? ax.n() : 0, cell = upper ? ax.n() - 1 : 0;
  if (range.lo[a] > face || range.hi[a] <= face) return;
  range.lo[a] = face;
  range.hi[a] = face + 1;
  const Strides cells(layout.ghost_cells()), faces(layout.owned_faces()),
      local(layout.ghost_faces());
  const double half = 0.5 * ax.width(cell), sign = upper ? -1.0 : 1.0;
  const long to_cell = (cell - face) * cells.step[a];
  for_each(range, [&](int i, int j, int k) {
    const double b = beta ? beta[local.at(i, j, k) * dim + a] : 1.0;
    u_out[faces.at(i, j, k) * dim + a] -= dt * b * sign * phi[cells.at(i, j, k) + to_cell] / half;
  });
}

}  // namespace

void copy_owned_faces(const Layout& layout, const double* u, double* u_out) {
  const int dim = layout.dim();
  const Strides local(layout.ghost_faces()), owned(layout.owned_faces());
  for_each(layout.owned_faces(), [&](int i, int j, int k) {
    const long from = local.at(i, j, k) * dim, to = owned.at(i, j, k) * dim;
    for (int d = 0; d < dim; ++d) u_out[to + d] = u[from + d];
  });
}

void correct_velocity(const Layout& layout, const BoundaryConditions& bc, const double* u,
                      const double* phi, double dt, double* u_out, const double* beta) {
  const int dim = layout.dim();
  copy_owned_faces(layout, u, u_out);
  add_gradient(layout, phi, -dt, u_out, beta);
  for (int s = 0; s < 2 * dim; ++s) {
    if (bc.outflow(static_cast<Side>(s)))
      correct_outflow(layout, static_cast<Side>(s), phi, dt, u_out, beta);
  }
}

}  // namespace parallax::eulerian
