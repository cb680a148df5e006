#include "eulerian/immersed.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace parallax::eulerian {

namespace {

// Below this fraction the wall link's weight 1 / theta is capped: a velocity point that close to
// the wall is held at nearly the wall's velocity either way, and the cap bounds the condition
// number of the Crank–Nicolson matrix.
constexpr double theta_floor = 1e-3;

}  // namespace

bool inside(const Vec& x, const Body& b) {
  return (x - b.center).squaredNorm() < b.radius * b.radius;
}

double crossing_fraction(const Vec& p, const Vec& q, const Body& body) {
  // |p + s (q - p) - c|^2 = R^2 for s in (0, 1]: the root where the segment enters the body.
  const Vec d = q - p, m = p - body.center;
  const double a = d.squaredNorm(), b = 2.0 * m.dot(d),
               c = m.squaredNorm() - body.radius * body.radius;
  const double disc = std::max(b * b - 4.0 * a * c, 0.0);
  const double s = (-b - std::sqrt(disc)) / (2.0 * a);
  return std::clamp(s, 0.0, 1.0);
}

ImmersedBoundary::ImmersedBoundary(const std::vector<Body>& bodies, const Layout& layout)
    : bodies_(bodies.size()) {
  const int dim = layout.dim();
  const StaggeredMetrics metrics(layout);
  const Strides owned(layout.owned_faces()), ghost(layout.ghost_faces());
  auto body_at = [&](const Vec& x) -> const Body* {
    for (const Body& b : bodies) {
      if (inside(x, b)) return &b;
    }
    return nullptr;
  };
  for (int d = 0; d < dim; ++d) {
    for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const Vec x = layout.face_point(d, i, j, k);
      const long o = owned.at(i, j, k) * dim + d;
      if (body_at(x)) {
        solid_.push_back(o);
        return;
      }
      for (int a = 0; a < dim; ++a) {
        for (int dir = -1; dir <= 1; dir += 2) {
          int n[3] = {i, j, k};
          n[a] += dir;
          const Vec y = layout.face_point(d, n[0], n[1], n[2]);
          const Body* b = body_at(y);
          if (!b) continue;
          const StaggeredAxis& m = metrics.at(d, a);
          Link l;
          l.owned = o;
          l.self = ghost.at(i, j, k) * dim + d;
          l.neighbour = ghost.at(n[0], n[1], n[2]) * dim + d;
          l.coefficient = dir > 0 ? m.up()[idx[a]] : m.down()[idx[a]];
          l.theta = std::max(crossing_fraction(x, y, *b), theta_floor);
          l.volume = layout.face_volume(d, i, j, k);
          links_.push_back(l);
        }
      }
    });
  }
}

void ImmersedBoundary::correct_laplacian(const double* u, double scale, const double* weight,
                                         double* out) const {
  for (const Link& l : links_) {
    const double c = u[l.self];
    const double change = l.coefficient * ((0.0 - c) / l.theta - (u[l.neighbour] - c));
    out[l.owned] += scale * change * (weight ? weight[l.owned] : 1.0);
  }
}

void ImmersedBoundary::add_stiffness_diagonal(double nu, double* diagonal) const {
  for (const Link& l : links_)
    diagonal[l.owned] += nu * l.volume * l.coefficient * (1.0 / l.theta - 1.0);
  for (long s : solid_) diagonal[s] = 0.0;
}

std::string ImmersedBoundary::describe() const {
  return fmt::format("{} fixed circle(s), sharp no-slip walls on the grid lines", bodies_);
}

}  // namespace parallax::eulerian
