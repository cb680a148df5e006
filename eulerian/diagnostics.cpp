#include "eulerian/diagnostics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/nan_max.h"
#include "core/parallel.h"

namespace parallax::eulerian {

double kinetic_energy(const Layout& layout, PetscVec u_local, double density) {
  const int dim = layout.dim();
  const Strides at(layout.ghost_faces());
  ReadArray u(u_local);
  double sum = 0.0;
  for (int d = 0; d < dim; ++d) {
    for_each(layout.domain_faces(d), [&](int i, int j, int k) {
      const double v = u[at.at(i, j, k) * dim + d];
      sum += layout.face_volume(d, i, j, k) * v * v;
    });
  }
  return 0.5 * density * sum_all(sum);
}

double enstrophy(const Layout& layout, PetscVec u_local) {
  const int dim = layout.dim();
  const Strides at(layout.ghost_faces());
  ReadArray u(u_local);
  double sum = 0.0, volume = 0.0;
  // Component c of the vorticity on the edges along c: at the lower corner (x_a, x_b) of the cell
  // in the plane of the other two axes a, b, from u_b on the faces either side along a and u_a on
  // those either side along b; the edge's dual cell spans half of each neighbouring cell in that
  // plane and the cell's width along c. In 2D only the component normal to the plane exists.
  for (int c = dim == 2 ? 2 : 0; c < 3; ++c) {
    const int a = (c + 1) % 3, b = (c + 2) % 3;
    for_each(layout.owned_cells(), [&](int i, int j, int k) {
      const std::array<int, 3> n{i, j, k};
      std::array<int, 3> na = n, nb = n;
      --na[a], --nb[b];
      const double da = layout.axis(a).spacing(n[a]), db = layout.axis(b).spacing(n[b]);
      const long here = at.at(i, j, k) * dim;
      const double w = (u[here + b] - u[at.at(na[0], na[1], na[2]) * dim + b]) / da -
                       (u[here + a] - u[at.at(nb[0], nb[1], nb[2]) * dim + a]) / db;
      const double v = da * db * layout.axis(c).width(n[c]);
      sum += v * w * w;
      if (c == 2) volume += v;
    });
  }
  return 0.5 * sum_all(sum) / sum_all(volume);
}

double velocity_error_l2(const Layout& layout, PetscVec u_local, const ExactFlow& exact, double t) {
  const int dim = layout.dim();
  const Strides at(layout.ghost_faces());
  ReadArray u(u_local);
  double error = 0.0, norm = 0.0;
  for (int d = 0; d < dim; ++d) {
    for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
      const double v = layout.face_volume(d, i, j, k);
      const double e = exact.velocity(layout.face_point(d, i, j, k), t)[d];
      const double diff = u[at.at(i, j, k) * dim + d] - e;
      error += v * diff * diff;
      norm += v * e * e;
    });
  }
  error = sum_all(error);
  norm = sum_all(norm);
  return norm > 0.0 ? std::sqrt(error / norm) : std::sqrt(error);
}

double pressure_error_l2(const Layout& layout, PetscVec p_vec, const ExactFlow& exact,
                         double density, double t) {
  const Strides at(layout.owned_cells());
  ReadArray p(p_vec);
  double volume = 0.0, mean_h = 0.0, mean_e = 0.0;
  for_each(layout.owned_cells(), [&](int i, int j, int k) {
    const double v = layout.cell_volume(i, j, k);
    volume += v;
    mean_h += v * p[at.at(i, j, k)];
    mean_e += v * exact.pressure(layout.cell_point(i, j, k), t) / density;
  });
  volume = sum_all(volume);
  mean_h = sum_all(mean_h) / volume;
  mean_e = sum_all(mean_e) / volume;
  double error = 0.0, norm = 0.0;
  for_each(layout.owned_cells(), [&](int i, int j, int k) {
    const double v = layout.cell_volume(i, j, k);
    const double e = exact.pressure(layout.cell_point(i, j, k), t) / density - mean_e;
    const double diff = p[at.at(i, j, k)] - mean_h - e;
    error += v * diff * diff;
    norm += v * e * e;
  });
  error = sum_all(error);
  norm = sum_all(norm);
  return norm > 0.0 ? std::sqrt(error / norm) : std::sqrt(error);
}

double mean_current_error(const Layout& layout, PetscVec u_local, const Gerstner& wave, double t) {
  if (layout.dim() != 2 || !layout.axis(0).periodic()) return NAN;
  const Axis &x = layout.axis(0), &y = layout.axis(1);
  const Strides at(layout.ghost_faces());
  ReadArray u(u_local);
  std::vector<double> rows(y.n(), 0.0);
  for_each(layout.momentum_faces(0),
           [&](int i, int j, int) { rows[j] += u[at.at(i, j, 0) * 2] * x.spacing(i); });
  MPI_Allreduce(MPI_IN_PLACE, rows.data(), static_cast<int>(rows.size()), MPI_DOUBLE, MPI_SUM,
                world());
  double worst = 0.0, scale = 0.0;
  for (int j = 0; j < y.n(); ++j) {
    const double exact = wave.mean_current(y.centre(j), t);
    worst = max_or_nan(worst, std::abs(rows[j] / (x.hi() - x.lo()) - exact));
    scale = std::max(scale, std::abs(exact));
  }
  return worst / scale;
}

void sample_velocity(const Layout& layout, PetscVec u_local, std::span<const Vec> points,
                     std::span<Vec> out) {
  const int dim = layout.dim();
  const Strides at(layout.ghost_faces());
  const IndexBox& owned = layout.owned_cells();
  ReadArray u(u_local);
  std::vector<double> sums(4 * points.size(), 0.0);
  for (std::size_t p = 0; p < points.size(); ++p) {
    double x[3] = {points[p][0], points[p][1], points[p][2]};
    int cell[3] = {0, 0, 0};
    bool inside = true;
    for (int a = 0; a < dim; ++a) {
      const Axis& ax = layout.axis(a);
      if (!ax.periodic() && (x[a] < ax.lo() - 1e-12 * (ax.hi() - ax.lo()) ||
                             x[a] > ax.hi() + 1e-12 * (ax.hi() - ax.lo()))) {
        inside = false;
        break;
      }
      if (ax.periodic()) {
        const double len = ax.hi() - ax.lo();
        x[a] = ax.lo() + std::fmod(std::fmod(x[a] - ax.lo(), len) + len, len);
      }
      cell[a] = ax.cell(x[a]);
      if (cell[a] < owned.lo[a] || cell[a] >= owned.hi[a]) inside = false;
    }
    if (!inside) continue;
    for (int d = 0; d < dim; ++d) {
      int base[3] = {0, 0, 0};
      double w[3] = {0.0, 0.0, 0.0};
      for (int a = 0; a < dim; ++a) {
        const Axis& ax = layout.axis(a);
        const int c = cell[a];
        if (a == d) {
          base[a] = c;
          w[a] = (x[a] - ax.face(c)) / ax.width(c);
        } else {
          base[a] = x[a] >= ax.centre(c) ? c : c - 1;
          w[a] = (x[a] - ax.centre(base[a])) / (ax.centre(base[a] + 1) - ax.centre(base[a]));
        }
      }
      double value = 0.0;
      for (int m = 0; m < (1 << dim); ++m) {
        int idx[3] = {base[0], base[1], base[2]};
        double weight = 1.0;
        for (int a = 0; a < dim; ++a) {
          const int bit = (m >> a) & 1;
          idx[a] += bit;
          weight *= bit ? w[a] : 1.0 - w[a];
        }
        value += weight * u[at.at(idx[0], idx[1], idx[2]) * dim + d];
      }
      sums[4 * p + d] = value;
    }
    sums[4 * p + 3] = 1.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM,
                world());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double owners = sums[4 * p + 3];
    out[p] = owners > 0.0 ? Vec(Vec(sums[4 * p], sums[4 * p + 1], sums[4 * p + 2]) / owners)
                          : Vec(Vec::Constant(NAN));
  }
}

std::array<Vec, 3> mac_staggering() {
  std::array<Vec, 3> at;
  for (int d = 0; d < 3; ++d) {
    at[d] = Vec::Constant(0.5);
    at[d][d] = 0.0;  // component d on the faces normal to axis d
  }
  return at;
}

ResolutionInfo grid_resolution(const Layout& layout) {
  ResolutionInfo r;
  for (int a = 0; a < layout.dim(); ++a) r.cells.push_back(layout.axis(a).n());
  r.unknowns = layout.cell_count();
  r.h = layout.grid().min_width();
  return r;
}

}  // namespace parallax::eulerian
