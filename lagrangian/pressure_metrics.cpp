#include "lagrangian/pressure_metrics.h"

#include <cmath>
#include <vector>

#include "core/nan_max.h"
#include "core/parallel.h"

namespace parallax::lagrangian {

void add_pressure_metrics(Metrics& m, const LabelGrid& grid, const LabelFlow& flow,
                          const LabelState& s, const Vec& rho_g) {
  VecHandle dl = local_vector(grid.nodes()), pl = local_vector(grid.vertices());
  to_local(grid.nodes(), s.d, dl);
  to_local(grid.vertices(), s.p, pl);
  const DofArray d(grid.nodes(), dl, false), p(grid.vertices(), pl, false);
  const GaussTables& t = gauss_tables();
  const Gerstner* wave = flow.wave();
  const IndexRange& r = grid.owned_elements();
  // Weighted sums: w, w dp, w dp^2, w p, w p^2 (dp = p_h - p_exact).
  double sums[5] = {0, 0, 0, 0, 0};
  const int rows = 3 * grid.elements_b();
  std::vector<double> hi(rows, -INFINITY), neg_lo(rows, -INFINITY);
  for (int ej = r.j0; ej < r.j1; ++ej) {
    const double hb = grid.element_height(ej), area = 0.25 * grid.element_width() * hb;
    for (int ei = r.i0; ei < r.i1; ++ei) {
      const Nodal2 x = grid.positions(d, ei, ej);
      for (int g = 0; g < gauss_points; ++g) {
        const Vec xg(value(x.x, t.n[g]), value(x.y, t.n[g]), 0.0);
        const auto phi = psi(g);
        double ph = rho_g.dot(xg);
        for (int k = 0; k < pressure_modes; ++k) ph += phi[k] * p(ei + k % 2, ej + k / 2)[0];
        const double b = grid.element_b(ej) + 0.5 * hb * (t.eta[g] + 1.0);
        const double exact = wave ? wave->label_pressure(b) : flow.pressure(xg, s.t);
        const double w = t.weight[g] * area, dp = ph - exact;
        sums[0] += w, sums[1] += w * dp, sums[2] += w * dp * dp;
        sums[3] += w * exact, sums[4] += w * exact * exact;
        const int row = 3 * ej + g / 3;
        hi[row] = std::max(hi[row], ph);
        neg_lo[row] = std::max(neg_lo[row], -ph);
      }
    }
  }
  double total[5];
  MPI_Allreduce(sums, total, 5, MPI_DOUBLE, MPI_SUM, world());
  const double mean = wave ? 0.0 : 1.0;  // Taylor–Green: remove the means
  const double err = total[2] - mean * total[1] * total[1] / total[0];
  const double norm = total[4] - mean * total[3] * total[3] / total[0];
  // Round-off can leave err a hair below zero; a NaN stays NaN (std::max(0.0, NaN) is 0).
  m["pressure_error_l2_native"] = norm > 0 ? std::sqrt((err < 0.0 ? 0.0 : err) / norm) : NAN;
  if (!wave) return;
  std::vector<double> ghi(rows), gneg(rows);
  MPI_Allreduce(hi.data(), ghi.data(), rows, MPI_DOUBLE, MPI_MAX, world());
  MPI_Allreduce(neg_lo.data(), gneg.data(), rows, MPI_DOUBLE, MPI_MAX, world());
  double spread = 0.0;
  for (int k = 0; k < rows; ++k) spread = max_or_nan(spread, ghi[k] + gneg[k]);
  m["isobar_deviation_max"] = spread / (rho_g.norm() * wave->amplitude());
}

}  // namespace parallax::lagrangian
