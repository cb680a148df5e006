#include "eulerian/boundary.h"

#include <algorithm>

namespace parallax::eulerian {

namespace {

bool uses_exact(const Boundary& b) {
  return b.kind == BoundaryKind::exact ||
         (b.kind == BoundaryKind::inflow && b.profile == InflowProfile::exact);
}

// Whether this rank holds the boundary faces of side (axis a, lower or upper).
bool touches(const Layout& layout, int a, bool upper) {
  const IndexBox& owned = layout.owned_faces();
  return upper ? owned.hi[a] == layout.axis(a).n() + 1 : owned.lo[a] == 0;
}

// The ghosted index range of the entries of component d that have a position (faces -1 .. n + 1
// along d, centres -1 .. n across).
IndexBox positioned(const Layout& layout, int d) {
  IndexBox b = layout.ghost_faces();
  for (int a = 0; a < layout.dim(); ++a) {
    b.lo[a] = std::max(b.lo[a], -1);
    b.hi[a] = std::min(b.hi[a], layout.axis(a).n() + (a == d ? 2 : 1));
  }
  return b;
}

}  // namespace

BoundaryConditions::BoundaryConditions(const Scene& scene, const Layout& layout)
    : layout_(layout),
      sides_(scene.domain.sides),
      lo_(scene.domain.lo),
      length_(scene.domain.hi - scene.domain.lo) {
  for (int s = 0; s < 2 * layout.dim(); ++s) {
    if (uses_exact(sides_[s])) exact_ = make_exact_flow(scene);
    if (uses_exact(sides_[s]) || sides_[s].sine_half_period > 0.0) unsteady_ = true;
  }
}

bool BoundaryConditions::any_outflow() const {
  for (int s = 0; s < 2 * layout_.dim(); ++s) {
    if (sides_[s].kind == BoundaryKind::outflow) return true;
  }
  return false;
}

Tangential BoundaryConditions::tangential(Side s) const {
  const Boundary& b = sides_[static_cast<int>(s)];
  if (b.kind == BoundaryKind::outflow || (b.kind == BoundaryKind::wall && b.slip)) {
    return Tangential::neumann;
  }
  return Tangential::dirichlet;
}

Vec BoundaryConditions::value(Side s, const Vec& x, double t) const {
  const Boundary& b = sides_[static_cast<int>(s)];
  const int a = side_axis(s);
  if (uses_exact(b)) return exact_->velocity(x, t);
  if (b.kind == BoundaryKind::inflow) {
    double speed = b.inflow_velocity * b.inflow_factor(t) * (side_is_upper(s) ? -1.0 : 1.0);
    if (b.profile == InflowProfile::parabolic) {
      for (int c = 0; c < layout_.dim(); ++c) {
        if (c == a) continue;
        const double r = (x[c] - lo_[c]) / length_[c];
        speed *= 4.0 * r * (1.0 - r);
      }
    }
    Vec u = Vec::Zero();
    u[a] = speed;
    return u;
  }
  if (b.kind == BoundaryKind::wall) return b.wall_velocity;
  return Vec::Zero();
}

void BoundaryConditions::fill_homogeneous(double* u) const {
  for (int s = 0; s < 2 * layout_.dim(); ++s) {
    const Side side = static_cast<Side>(s);
    if (!periodic(side) && touches(layout_, side_axis(side), side_is_upper(side))) {
      fill_side(u, side, 0.0, true);
    }
  }
  extrapolate_outflow(u);
}

void BoundaryConditions::fill(double* u, double t) const {
  for (int s = 0; s < 2 * layout_.dim(); ++s) {
    const Side side = static_cast<Side>(s);
    if (!periodic(side) && touches(layout_, side_axis(side), side_is_upper(side))) {
      fill_side(u, side, t, false);
    }
  }
}

void BoundaryConditions::fill_side(double* u, Side s, double t, bool homogeneous) const {
  const int dim = layout_.dim(), a = side_axis(s);
  const bool upper = side_is_upper(s);
  const int n = layout_.axis(a).n();
  const double wall = upper ? layout_.axis(a).hi() : layout_.axis(a).lo();
  const Strides at(layout_.ghost_faces());
  for (int d = 0; d < dim; ++d) {
    IndexBox range = positioned(layout_, d);
    if (d == a) {
      if (!normal_given(s)) continue;
      range.lo[a] = upper ? n : 0;
      range.hi[a] = range.lo[a] + 1;
      for_each(range, [&](int i, int j, int k) {
        u[at.at(i, j, k) * dim + d] =
            homogeneous ? 0.0 : value(s, layout_.face_point(d, i, j, k), t)[d];
      });
      continue;
    }
    const int ghost = upper ? n : -1, inside = upper ? n - 1 : 0;
    range.lo[a] = ghost;
    range.hi[a] = ghost + 1;
    const long offset = (inside - ghost) * at.step[a];
    const bool dirichlet = tangential(s) == Tangential::dirichlet;
    for_each(range, [&](int i, int j, int k) {
      const long g = at.at(i, j, k) * dim + d, in = g + offset * dim;
      if (!dirichlet) {
        u[g] = u[in];
        return;
      }
      if (homogeneous) {
        u[g] = -u[in];
        return;
      }
      Vec x = layout_.face_point(d, i, j, k);
      x[a] = wall;
      u[g] = 2.0 * value(s, x, t)[d] - u[in];
    });
  }
}

void BoundaryConditions::extrapolate_outflow(double* u) const {
  const int dim = layout_.dim();
  const Strides at(layout_.ghost_faces());
  for (int s = 0; s < 2 * dim; ++s) {
    const Side side = static_cast<Side>(s);
    const int a = side_axis(side);
    const bool upper = side_is_upper(side);
    if (!outflow(side) || !touches(layout_, a, upper)) continue;
    IndexBox range = positioned(layout_, a);
    const int n = layout_.axis(a).n();
    range.lo[a] = upper ? n : 0;
    range.hi[a] = range.lo[a] + 1;
    const long before = (upper ? -1 : 1) * at.step[a];
    for_each(range, [&](int i, int j, int k) {
      const long f = at.at(i, j, k) * dim + a;
      u[f] = u[f + before * dim];
    });
  }
}

}  // namespace parallax::eulerian
