#include "sph/cell_grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "sph/system_limits.h"

namespace parallax::sph {

CellGrid::CellGrid(int dim, const Vec& lo, const Vec& hi, double min_size,
                   std::array<bool, 3> periodic)
    : dim_(dim), lo_(lo), periodic_(periodic) {
  for (int a = 0; a < dim; ++a) {
    const double length = hi[a] - lo[a];
    int n = std::max(1, static_cast<int>(std::floor(length / min_size)));
    if (periodic[a]) {
      if (n < 3) {
        throw InputError(
            fmt::format("the periodic box is {:g} m long along {}, under three kernel "
                        "supports ({:g} m each): refine the particle spacing",
                        length, "xyz"[a], min_size));
      }
      period_[a] = length;
    }
    n_[a] = n;
    size_[a] = length / n;
    inv_size_[a] = 1.0 / size_[a];
  }
}

long CellGrid::cell_of(const double* x) const {
  long index = 0, stride = 1;
  for (int a = 0; a < dim_; ++a) {
    // Clamped as a double first: a particle far beyond the grid (in flight above an open
    // side) must not overflow the integer.
    const double c = std::floor((x[a] - lo_[a]) * inv_size_[a]);
    const int i = static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n_[a] - 1)));
    index += i * stride;
    stride *= n_[a];
  }
  return index;
}

namespace {

// A neighbour cell index along one axis: wrapped with its image shift, or -1 when outside.
int neighbour_index(int i, int n, bool periodic, double period, double& shift) {
  shift = 0.0;
  if (i >= 0 && i < n) return i;
  if (!periodic) return -1;
  shift = i < 0 ? -period : period;
  return i < 0 ? i + n : i - n;
}

}  // namespace

int CellGrid::ranges(long c, const CellList& sources, Range* out) const {
  if (sources.empty()) return 0;
  const int ci = static_cast<int>(c % n_[0]);
  const int cj = static_cast<int>((c / n_[0]) % n_[1]);
  const int ck = static_cast<int>(c / (static_cast<long>(n_[0]) * n_[1]));
  const int kz = dim_ == 3 ? 1 : 0;
  int count = 0;
  for (int dk = -kz; dk <= kz; ++dk) {
    double sz = 0.0;
    const int k = dim_ == 3 ? neighbour_index(ck + dk, n_[2], periodic_[2], period_[2], sz) : 0;
    if (k < 0) continue;
    for (int dj = -1; dj <= 1; ++dj) {
      double sy = 0.0;
      const int j = neighbour_index(cj + dj, n_[1], periodic_[1], period_[1], sy);
      if (j < 0) continue;
      const long row = (static_cast<long>(k) * n_[1] + j) * n_[0];
      // The x-range ci-1..ci+1 as up to two contiguous pieces (split at a periodic edge).
      auto add = [&](int first, int last, double sx) {
        const int b = sources.begin(row + first), e = sources.end(row + last);
        if (b < e) out[count++] = Range{b, e, {sx, sy, sz}};
      };
      const int lo = ci - 1, hi = ci + 1;
      if (lo >= 0 && hi < n_[0]) {
        add(lo, hi, 0.0);
      } else if (!periodic_[0]) {
        add(std::max(lo, 0), std::min(hi, n_[0] - 1), 0.0);
      } else if (lo < 0) {
        add(0, hi, 0.0);
        add(n_[0] - 1, n_[0] - 1, -period_[0]);
      } else {
        add(lo, n_[0] - 1, 0.0);
        add(0, 0, period_[0]);
      }
    }
  }
  return count;
}

std::vector<int> CellList::sort(const CellGrid& grid, const Axes& x, long n) {
  const long cells = grid.cells();
  start_.assign(cells + 1, 0);
  cell_.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_from)
  for (long i = 0; i < n; ++i) {
    const double p[3] = {x[0][i], x[1][i], x[2][i]};
    cell_[i] = grid.cell_of(p);
  }
  for (long i = 0; i < n; ++i) ++start_[cell_[i] + 1];
  for (long c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  std::vector<int> order(n), next(start_.begin(), start_.end() - 1);
  for (long i = 0; i < n; ++i) order[next[cell_[i]]++] = static_cast<int>(i);
  return order;
}

}  // namespace parallax::sph
