#include "core/grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace parallax {
namespace {

void check_box(int dim, const Vec& lo, const Vec& hi, const std::array<int, 3>& cells) {
  if (dim != 2 && dim != 3) throw InputError(fmt::format("grid: dimension {} is not 2 or 3", dim));
  for (int a = 0; a < dim; ++a) {
    if (cells[a] < 1)
      throw InputError(fmt::format("grid: axis {} needs at least one cell, not {}", a, cells[a]));
    if (!(hi[a] > lo[a]))
      throw InputError(fmt::format("grid: axis {} has hi {} not above lo {}", a, hi[a], lo[a]));
  }
}

// Faces of the tanh map x(s) = lo + L (1 + tanh(beta (2s - 1)) / tanh(beta)) / 2 at s = i / n.
std::vector<double> tanh_faces(double lo, double hi, int n, double beta) {
  std::vector<double> f(static_cast<std::size_t>(n) + 1);
  const double length = hi - lo;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    // Below ~1e-8 the ratio of tanh values is uniform to round-off and would lose digits.
    const double r =
        std::abs(beta) < 1e-8 ? 2.0 * s - 1.0 : std::tanh(beta * (2.0 * s - 1.0)) / std::tanh(beta);
    f[i] = lo + length * 0.5 * (1.0 + r);
  }
  f.front() = lo;  // exact ends, whatever the rounding inside
  f.back() = hi;
  return f;
}

}  // namespace

CartesianGrid CartesianGrid::uniform(int dim, const Vec& lo, const Vec& hi,
                                     const std::array<int, 3>& cells) {
  return stretched(dim, lo, hi, cells, {0.0, 0.0, 0.0});
}

CartesianGrid CartesianGrid::stretched(int dim, const Vec& lo, const Vec& hi,
                                       const std::array<int, 3>& cells,
                                       const std::array<double, 3>& beta) {
  check_box(dim, lo, hi, cells);
  std::array<std::vector<double>, 3> faces;
  for (int a = 0; a < dim; ++a) faces[a] = tanh_faces(lo[a], hi[a], cells[a], beta[a]);
  return from_faces(dim, std::move(faces));
}

namespace {

// Sizes of m cells growing from h up to h_max that fill `length`: the growth rate (at most
// `growth`) is found by bisection, so the first cell stays near h; when even uniform cells of h
// overfill the length, m equal cells.
std::vector<double> growing_cells(double length, double h, double growth, double h_max, int m) {
  auto cells = [&](double g) {
    std::vector<double> s(m);
    double size = h;
    for (int k = 0; k < m; ++k) s[k] = size = std::min(size * g, h_max);
    return s;
  };
  auto total = [](const std::vector<double>& s) {
    double sum = 0.0;
    for (double v : s) sum += v;
    return sum;
  };
  if (m == 0) return {};
  if (m * h >= length) return std::vector<double>(m, length / m);
  double lo = 1.0, hi = growth;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (total(cells(mid)) < length ? lo : hi) = mid;
  }
  std::vector<double> s = cells(hi);
  const double scale = length / total(s);
  for (double& v : s) v *= scale;
  return s;
}

// The fewest cells growing from h that cover `length` (0 when length is under half a cell).
int cells_to_cover(double length, double h, double growth, double h_max) {
  if (length < 0.5 * h) return 0;
  double size = h, sum = 0.0;
  int m = 0;
  while (sum < length) {
    size = std::min(size * growth, h_max);
    sum += size;
    ++m;
  }
  // The last cell is shrunk or the cells stretched, whichever changes them less.
  if (m > 1 && sum - length > 0.5 * size) --m;
  return m;
}

}  // namespace

std::vector<double> graded_faces(double lo, double hi, double block_lo, double block_hi, double h,
                                 double growth, double h_max, int multiple) {
  if (!(hi > lo) || !(h > 0.0) || !(growth >= 1.0) || !(h_max >= h) || multiple < 1) {
    throw InputError(
        fmt::format("grid: cannot grade [{}, {}] with spacing {}, growth {}, largest cell {}", lo,
                    hi, h, growth, h_max));
  }
  block_lo = std::clamp(block_lo, lo, hi);
  block_hi = std::clamp(block_hi, block_lo, hi);
  int below = cells_to_cover(block_lo - lo, h, growth, h_max);
  int above = cells_to_cover(hi - block_hi, h, growth, h_max);
  if (below == 0) block_lo = lo;
  if (above == 0) block_hi = hi;
  int inside = std::max(1, static_cast<int>(std::lround((block_hi - block_lo) / h)));
  const int total = below + inside + above;
  int extra = (multiple - total % multiple) % multiple;
  // Extra cells go to the longer outer part, which then grows a little more slowly, when its
  // cells stay at least h; otherwise into the block, whose cells shrink a little.
  const bool lower = block_lo - lo > hi - block_hi;
  const double room = lower ? block_lo - lo : hi - block_hi;
  const int outer = lower ? below : above;
  if (outer > 0 && (outer + extra) * h <= room) {
    (lower ? below : above) += extra;
  } else {
    inside += extra;
  }
  std::vector<double> faces;
  faces.reserve(below + inside + above + 1);
  const auto low = growing_cells(block_lo - lo, h, growth, h_max, below);
  faces.push_back(lo);
  for (int k = below - 1; k >= 0; --k) faces.push_back(faces.back() + low[k]);
  if (below > 0) faces.back() = block_lo;
  for (int k = 1; k <= inside; ++k) {
    faces.push_back(block_lo + (block_hi - block_lo) * k / inside);
  }
  const auto high = growing_cells(hi - block_hi, h, growth, h_max, above);
  for (int k = 0; k < above; ++k) faces.push_back(faces.back() + high[k]);
  faces.back() = hi;
  return faces;
}

CartesianGrid CartesianGrid::from_faces(int dim, std::array<std::vector<double>, 3> faces) {
  if (dim != 2 && dim != 3) throw InputError(fmt::format("grid: dimension {} is not 2 or 3", dim));
  // A 2D grid is one cell thick in z; its z faces are a nominal unit depth unless given.
  if (dim == 2 && faces[2].empty()) faces[2] = {0.0, 1.0};
  for (int a = 0; a < 3; ++a) {
    const auto& f = faces[a];
    if (f.size() < 2)
      throw InputError(fmt::format("grid: axis {} needs at least 2 faces, has {}", a, f.size()));
    if (a >= dim && f.size() != 2)
      throw InputError(fmt::format("grid: a 2D grid has one cell along z, not {}", f.size() - 1));
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
      if (!(f[i + 1] > f[i]) || !std::isfinite(f[i + 1]) || !std::isfinite(f[i]))
        throw InputError(fmt::format("grid: faces along axis {} do not increase at {} ({} then {})",
                                     a, i, f[i], f[i + 1]));
    }
  }
  CartesianGrid g;
  g.dim_ = dim;
  g.faces_ = std::move(faces);
  return g;
}

std::size_t CartesianGrid::cell_count() const {
  std::size_t n = 1;
  for (int a = 0; a < dim_; ++a) n *= static_cast<std::size_t>(std::max(cells(a), 0));
  return n;
}

double CartesianGrid::min_width() const {
  double w = std::numeric_limits<double>::infinity();
  for (int a = 0; a < dim_; ++a)
    for (int i = 0; i < cells(a); ++i) w = std::min(w, width(a, i));
  return w;
}

bool CartesianGrid::is_uniform(int axis, double rtol) const {
  if (axis >= dim_ || cells(axis) < 1) return true;
  const double mean = (faces_[axis].back() - faces_[axis].front()) / cells(axis);
  for (int i = 0; i < cells(axis); ++i)
    if (std::abs(width(axis, i) - mean) > rtol * mean) return false;
  return true;
}

Vec CartesianGrid::lo() const {
  Vec v = Vec::Zero();
  for (int a = 0; a < dim_; ++a) v[a] = faces_[a].front();
  return v;
}

Vec CartesianGrid::hi() const {
  Vec v = Vec::Zero();
  for (int a = 0; a < dim_; ++a) v[a] = faces_[a].back();
  return v;
}

void ParticleSet::resize(std::size_t n) {
  x.resize(n);
  y.resize(n);
  z.resize(n);
  for (auto& [name, values] : scalars) values.resize(n);
}

}  // namespace parallax
