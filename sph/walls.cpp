#include "sph/walls.h"
#include "sph/system_limits.h"

#include <array>
#include <cmath>

namespace parallax::sph {

namespace {

bool has_dummies(const Boundary& b) {
  return b.kind == BoundaryKind::wall || b.kind == BoundaryKind::exact;
}

bool is_open(const Boundary& b) {
  return b.kind == BoundaryKind::inflow || b.kind == BoundaryKind::outflow;
}

struct Dummy {
  Vec x = Vec::Zero(), u_wall = Vec::Zero();
  bool exact = false, viscous = false;
};

// The dummy at lattice index i (outside the box along at least one axis), if it is one.
bool dummy_at(const Scene& scene, const Settings& s, const std::array<int, 3>& i,
              const std::array<int, 3>& n, Dummy& out) {
  const Domain& d = scene.domain;
  bool outside = false, free_slip_only = true;
  for (int a = 0; a < s.dim; ++a) {
    if (i[a] >= 0 && i[a] < n[a]) {
      out.x[a] = d.lo[a] + (i[a] + 0.5) * s.dx;
      continue;
    }
    const bool upper = i[a] >= n[a];
    const Boundary& b = d.sides[2 * a + (upper ? 1 : 0)];
    out.x[a] = upper ? d.hi[a] + (i[a] - n[a] + 0.5) * s.dx : d.lo[a] + (i[a] + 0.5) * s.dx;
    // Beyond an open side the walls beside it go on under its buffer; that alone is no dummy.
    if (is_open(b)) continue;
    outside = true;
    out.exact = out.exact || b.kind == BoundaryKind::exact;
    free_slip_only = free_slip_only && b.kind == BoundaryKind::wall && b.slip;
    if (b.moving()) out.u_wall = b.wall_velocity;
  }
  out.viscous = !free_slip_only;
  return outside;
}

}  // namespace

int wall_layers(const Settings& s) {
  return static_cast<int>(std::ceil(s.support() / s.dx - 1e-9));
}

int buffer_layers(const Settings& s) {
  return wall_layers(s) + 1;
}

int lattice_cells(const Scene& scene, const Settings& s, int axis) {
  return std::max(1, static_cast<int>(std::lround(scene.domain.length(axis) / s.dx)));
}

void build_walls(const Scene& scene, const Settings& s, WallParticles& walls) {
  const Domain& d = scene.domain;
  const int layers = wall_layers(s);
  std::array<int, 3> n{1, 1, 1}, first{0, 0, 0}, last{1, 1, 1};
  for (int a = 0; a < s.dim; ++a) {
    n[a] = lattice_cells(scene, s, a);
    const auto reach = [&](const Boundary& b) {
      return has_dummies(b) ? layers : is_open(b) ? buffer_layers(s) : 0;
    };
    first[a] = -reach(d.sides[2 * a]);
    last[a] = n[a] + reach(d.sides[2 * a + 1]);
  }
  std::vector<Dummy> dummies;
  std::array<int, 3> i{0, 0, 0};
  for (i[2] = first[2]; i[2] < last[2]; ++i[2]) {
    for (i[1] = first[1]; i[1] < last[1]; ++i[1]) {
      for (i[0] = first[0]; i[0] < last[0]; ++i[0]) {
        Dummy dummy;
        if (dummy_at(scene, s, i, n, dummy)) dummies.push_back(dummy);
      }
    }
  }
  walls.resize(static_cast<long>(dummies.size()));
  walls.exact.clear();
  for (std::size_t k = 0; k < dummies.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      walls.x[a][k] = dummies[k].x[a];
      walls.u_wall[a][k] = walls.u_viscous[a][k] = dummies[k].u_wall[a];
    }
    walls.viscous_weight[k] = dummies[k].viscous ? 1.0 : 0.0;
    walls.mass[k] = s.rho0 * s.volume();
    walls.rho[k] = s.rho0;
    walls.inv_rho[k] = 1.0 / s.rho0;
    walls.volume[k] = s.volume();
    if (dummies[k].exact) walls.exact.push_back(static_cast<int>(k));
  }
}

void build_bodies(const Scene& scene, const Settings& s, WallParticles& walls) {
  if (scene.bodies.empty()) return;
  const std::string measured = scene.monitor.forces.empty() ? "" : scene.monitor.forces.front();
  struct Ring {
    double radius;
    int count;
    bool measured;
    Vec center;
  };
  std::vector<Ring> rings;
  long added = 0;
  for (const Body& body : scene.bodies) {
    for (int k = 0; k < wall_layers(s); ++k) {
      const double r = body.radius - (k + 0.5) * s.dx;
      if (r <= 0.25 * s.dx) break;
      const int count = std::max(3, static_cast<int>(std::lround(2.0 * M_PI * r / s.dx)));
      rings.push_back({r, count, body.name == measured, body.center});
      added += count;
    }
  }
  const long first = walls.size();
  WallParticles all = walls;
  all.resize(first + added);
  // resize cleared the columns: copy the side dummies back.
  for (long k = 0; k < first; ++k) {
    for (int a = 0; a < 3; ++a) {
      all.x[a][k] = walls.x[a][k], all.u_wall[a][k] = walls.u_wall[a][k];
      all.u_viscous[a][k] = walls.u_viscous[a][k];
    }
    all.viscous_weight[k] = walls.viscous_weight[k];
    all.mass[k] = walls.mass[k], all.rho[k] = walls.rho[k];
    all.inv_rho[k] = walls.inv_rho[k], all.volume[k] = walls.volume[k];
  }
  all.exact = walls.exact;
  long k = first;
  for (const Ring& ring : rings) {
    // Each particle holds its share of the ring's annulus (2 pi r dx); alternate rings are
    // turned by half a spacing so that the layers interlock.
    const double volume = 2.0 * M_PI * ring.radius * s.dx / ring.count;
    const double turn = (&ring - rings.data()) % 2 ? 0.5 : 0.0;
    for (int j = 0; j < ring.count; ++j, ++k) {
      const double theta = 2.0 * M_PI * (j + turn) / ring.count;
      all.x[0][k] = ring.center[0] + ring.radius * std::cos(theta);
      all.x[1][k] = ring.center[1] + ring.radius * std::sin(theta);
      all.x[2][k] = 0.0;
      all.viscous_weight[k] = 1.0;
      all.on_body[k] = ring.measured ? 1.0 : 0.0;
      all.volume[k] = volume;
      all.mass[k] = s.rho0 * volume;
      all.rho[k] = s.rho0;
      all.inv_rho[k] = 1.0 / s.rho0;
    }
  }
  walls = std::move(all);
}

ExactWalls::ExactWalls(const Scene& scene) {
  for (int side = 0; side < 2 * scene.domain.dim; ++side) {
    if (scene.domain.sides[side].kind == BoundaryKind::exact) flow_ = make_exact_flow(scene);
  }
}

void ExactWalls::update(WallParticles& walls, const Tait& eos, int dim, double t) const {
  if (!flow_) return;
  const long n = static_cast<long>(walls.exact.size());
#pragma omp parallel for schedule(static) if (n >= parallel_from)
  for (long k = 0; k < n; ++k) {
    const int w = walls.exact[k];
    const Vec x(walls.x[0][w], walls.x[1][w], walls.x[2][w]);
    const Vec u = flow_->velocity(x, t);
    const double p = flow_->pressure(x, t), rho = eos.density(p);
    for (int a = 0; a < dim; ++a) walls.u_wall[a][w] = walls.u_viscous[a][w] = u[a];
    walls.p[w] = p;
    walls.rho[w] = rho;
    walls.inv_rho[w] = 1.0 / rho;
    walls.p_over_rho2[w] = p / (rho * rho);
    walls.volume[w] = walls.mass[w] / rho;
  }
}

}  // namespace parallax::sph
