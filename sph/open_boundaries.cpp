#include "sph/open_boundaries.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "sph/walls.h"

namespace parallax::sph {

namespace {

Column& zone_of(System& s) {
  return s.fluid.extra.at("zone");
}

// Grows every state column by `count` zero entries; returns the first new index.
long append(FluidParticles& f, long count) {
  const long first = f.size();
  for (auto& [name, c] : f.state_columns()) c->resize(first + count, 0.0);
  f.resize_work();
  return first;
}

}  // namespace

OpenBoundaries::OpenBoundaries(const Scene& scene, const Settings& settings)
    : scene_(scene), settings_(settings), depth_(buffer_layers(settings) * settings.dx) {
  const Domain& d = scene.domain;
  for (int side = 0; side < 2 * d.dim; ++side) {
    const Boundary& b = d.sides[side];
    if (b.kind != BoundaryKind::inflow && b.kind != BoundaryKind::outflow) continue;
    OpenSide o;
    o.side = side;
    o.axis = side / 2;
    const bool upper = side % 2 == 1;
    o.face = upper ? d.hi[o.axis] : d.lo[o.axis];
    o.inward = upper ? -1.0 : 1.0;
    o.boundary = &b;
    sides_.push_back(o);
  }
}

Vec inflow_profile(const Scene& scene, int side, const Vec& x, double t) {
  const Boundary& b = scene.domain.sides[side];
  const Domain& d = scene.domain;
  const int axis = side / 2;
  double speed = b.inflow_velocity * b.inflow_factor(t) * (side % 2 ? -1.0 : 1.0);
  if (b.profile == InflowProfile::parabolic) {
    for (int c = 0; c < d.dim; ++c) {
      if (c == axis) continue;
      const double r = std::clamp((x[c] - d.lo[c]) / d.length(c), 0.0, 1.0);
      speed *= 4.0 * r * (1.0 - r);
    }
  }
  Vec u = Vec::Zero();
  u[axis] = speed;
  return u;
}

void OpenBoundaries::place(System& s) {
  FluidParticles& f = s.fluid;
  f.extra["zone"].assign(f.size(), 0.0);
  next_id_ = f.size();
  const Domain& d = scene_.domain;
  const int layers = buffer_layers(settings_);
  for (std::size_t k = 0; k < sides_.size(); ++k) {
    const OpenSide& o = sides_[k];
    std::array<int, 3> n{1, 1, 1};
    for (int a = 0; a < d.dim; ++a)
      n[a] = a == o.axis ? layers : lattice_cells(scene_, settings_, a);
    std::vector<Vec> at;
    std::array<int, 3> i{0, 0, 0};
    for (i[2] = 0; i[2] < n[2]; ++i[2]) {
      for (i[1] = 0; i[1] < n[1]; ++i[1]) {
        for (i[0] = 0; i[0] < n[0]; ++i[0]) {
          Vec x = Vec::Zero();
          for (int a = 0; a < d.dim; ++a) {
            x[a] = a == o.axis ? o.face - o.inward * (i[a] + 0.5) * settings_.dx
                               : d.lo[a] + (i[a] + 0.5) * settings_.dx;
          }
          at.push_back(x);
        }
      }
    }
    const long first = append(f, static_cast<long>(at.size()));
    Column& zone = zone_of(s);
    for (std::size_t j = 0; j < at.size(); ++j) {
      const long p = first + static_cast<long>(j);
      for (int a = 0; a < 3; ++a) f.x[a][p] = f.x_build[a][p] = at[j][a];
      f.rho[p] = settings_.rho0;
      f.mass[p] = settings_.rho0 * settings_.volume();
      f.id[p] = static_cast<double>(next_id_++);
      zone[p] = static_cast<double>(k + 1);
    }
  }
}

bool OpenBoundaries::exchange(System& s) {
  FluidParticles& f = s.fluid;
  Column& zone = zone_of(s);
  const long n = f.size();
  std::vector<char> drop;
  // Inflow particles that became fluid, with their side: each gets a replacement.
  std::vector<std::pair<long, int>> spawn;
  for (long i = 0; i < n; ++i) {
    const int z = static_cast<int>(zone[i]);
    if (z == 0) {
      for (std::size_t k = 0; k < sides_.size(); ++k) {
        const OpenSide& o = sides_[k];
        if (o.inward * (f.x[o.axis][i] - o.face) >= 0.0) continue;
        // Into an inflow buffer (pushed back near a wall, where the profile is slow): it
        // joins the buffer, counted as backflow.
        // Its zone is negative: when it crosses the face again it gets no replacement.
        const int side = static_cast<int>(k) + 1;
        zone[i] = static_cast<double>(o.inflow() ? -side : side);
        ++(o.inflow() ? backflow_ : outflow_);
        break;
      }
      continue;
    }
    if (z == retired) continue;
    const OpenSide& o = sides_[std::abs(z) - 1];
    const double inside = o.inward * (f.x[o.axis][i] - o.face);  // > 0: in the fluid
    if (o.inflow()) {
      if (inside >= 0.0) {
        zone[i] = 0.0;
        ++inflow_;
        if (z > 0) spawn.push_back({i, z});
      } else if (inside < -depth_) {
        if (drop.empty()) drop.assign(n, 0);
        drop[i] = 1;
        ++removed_;
      }
    } else if (inside > 0.0) {
      zone[i] = 0.0;  // back from the outflow buffer into the fluid
      --outflow_;
    } else if (inside < -depth_) {
      // Beyond the buffer's back: out of every fluid particle's reach. It stops there and is
      // removed with the next batch (removal rewrites every column: once per batch, not per
      // particle).
      zone[i] = retired;
      for (int a = 0; a < 3; ++a) f.u[a][i] = f.u_sweep[a][i] = 0.0;
      ++removed_;
      ++retired_;
    }
  }
  if (retired_ >= retire_batch) {
    if (drop.empty()) drop.assign(n, 0);
    for (long i = 0; i < n; ++i) drop[i] = drop[i] || zone[i] == retired;
    retired_ = 0;
  }
  if (spawn.empty() && drop.empty()) return false;
  if (!spawn.empty()) {
    const long first = append(f, static_cast<long>(spawn.size()));
    for (std::size_t j = 0; j < spawn.size(); ++j) {
      const auto [i, z] = spawn[j];
      const long p = first + static_cast<long>(j);
      const OpenSide& side = sides_[z - 1];
      for (int a = 0; a < 3; ++a) {
        f.x[a][p] = f.x[a][i];
        f.u[a][p] = f.u_sweep[a][p] = f.u[a][i];
      }
      f.x[side.axis][p] -= side.inward * depth_;
      for (int a = 0; a < 3; ++a) f.x_build[a][p] = f.x[a][p];
      // As every particle at t = 0: m = rho V, V = dx^d, with the buffer's density (the
      // lattice then carries the inflow's mass flux rho U, not rho0 U).
      f.rho[p] = f.rho[i];
      f.mass[p] = f.rho[i] * settings_.volume();
      f.id[p] = static_cast<double>(next_id_++);
      zone_of(s)[p] = static_cast<double>(z);
    }
    if (!drop.empty()) drop.resize(f.size(), 0);
  }
  if (!drop.empty()) f.remove(drop);
  return true;
}

void OpenBoundaries::prescribe(System& s, const Interactions& interactions) const {
  FluidParticles& f = s.fluid;
  const Column& zone = s.fluid.extra.at("zone");
  std::vector<long> index;
  std::vector<Vec> mirror;
  for (long i = 0; i < f.size(); ++i) {
    const int z = static_cast<int>(zone[i]);
    if (z == 0 || z == retired) continue;
    const OpenSide& o = sides_[std::abs(z) - 1];
    Vec x(f.x[0][i], f.x[1][i], f.x[2][i]);
    x[o.axis] = 2.0 * o.face - x[o.axis];
    index.push_back(i);
    mirror.push_back(x);
  }
  std::vector<PointState> state(mirror.size());
  interactions.fluid_state_at(s, mirror, state);
  // Per side: the mean mirrored pressure and outward normal velocity, the inflow's mean speed.
  const std::size_t ns = sides_.size();
  std::vector<double> p_mean(ns, 0.0), un_mean(ns, 0.0), count(ns, 0.0);
  double inflow_speed = 0.0, inflow_count = 0.0;
  for (std::size_t j = 0; j < index.size(); ++j) {
    const long i = index[j];
    const int k = std::abs(static_cast<int>(zone[i])) - 1;
    const OpenSide& o = sides_[k];
    if (o.inflow()) {
      const Vec x(f.x[0][i], f.x[1][i], f.x[2][i]);
      inflow_speed += o.inward * inflow_profile(scene_, o.side, x, s.time)[o.axis];
      inflow_count += 1.0;
    } else if (state[j].weight > 0.0) {
      p_mean[k] += state[j].p;
      un_mean[k] -= o.inward * state[j].u[o.axis];
      count[k] += 1.0;
    }
  }
  const bool has_inflow = inflow_count > 0.0;
  if (has_inflow) inflow_speed /= inflow_count;
  const double p_ref = settings_.outflow_pressure;
  std::vector<double> p_out(ns, p_ref);
  for (std::size_t k = 0; k < ns; ++k) {
    if (sides_[k].inflow() || count[k] == 0.0 || !has_inflow) continue;
    p_out[k] =
        p_ref + 0.5 * (p_mean[k] / count[k] - p_ref +
                       settings_.rho0 * settings_.c0 * (un_mean[k] / count[k] - inflow_speed));
  }
  for (std::size_t j = 0; j < index.size(); ++j) {
    const long i = index[j];
    const int k = std::abs(static_cast<int>(zone[i])) - 1;
    const OpenSide& o = sides_[k];
    Vec u = Vec::Zero();
    double p = 0.0;
    if (o.inflow()) {
      u = inflow_profile(scene_, o.side, Vec(f.x[0][i], f.x[1][i], f.x[2][i]), s.time);
      if (state[j].weight > 0.0) p = state[j].p;
    } else {
      if (state[j].weight > 0.0) u = state[j].u;
      p = p_out[k];
    }
    const double rho = s.eos.density(p), ir = 1.0 / rho;
    for (int a = 0; a < s.dim(); ++a) f.u[a][i] = f.u_sweep[a][i] = u[a];
    f.rho[i] = rho;
    f.p[i] = p;
    f.p_over_rho2[i] = p * ir * ir;
    f.inv_rho[i] = ir;
    f.volume[i] = f.mass[i] * ir;
  }
}

void OpenBoundaries::clear_forces(System& s) const {
  FluidParticles& f = s.fluid;
  const Column& zone = f.extra.at("zone");
  for (long i = 0; i < f.size(); ++i) {
    if (zone[i] == 0.0) continue;
    for (int a = 0; a < 3; ++a) f.force[a][i] = 0.0;
  }
}

void OpenBoundaries::clear_density_rates(System& s) const {
  FluidParticles& f = s.fluid;
  const Column& zone = f.extra.at("zone");
  for (long i = 0; i < f.size(); ++i) {
    if (zone[i] != 0.0) f.drho[i] = 0.0;
  }
}

long OpenBoundaries::fluid_count(const System& s) const {
  const Column& zone = s.fluid.extra.at("zone");
  long n = 0;
  for (double z : zone) n += z == 0.0 ? 1 : 0;
  return n;
}

void OpenBoundaries::add_metrics(const System& s, Metrics& m) const {
  const long fluid = fluid_count(s);
  m["particles_inflow"] = static_cast<double>(inflow_);
  m["particles_outflow"] = static_cast<double>(outflow_);
  m["particles_backflow"] = static_cast<double>(backflow_);
  m["fluid_particles"] = static_cast<double>(fluid);
  // How well the particles fill the fluid's space: sum V over the box's area less the bodies'
  // (1 when the volumes m / rho tile it; SPH's continuity does not hold it there).
  const Column& zone = s.fluid.extra.at("zone");
  double volume = 0.0;
  for (long i = 0; i < s.fluid.size(); ++i) {
    if (zone[i] == 0.0) volume += s.fluid.mass[i] / s.fluid.rho[i];
  }
  double area = 1.0;
  for (int a = 0; a < scene_.domain.dim; ++a) area *= scene_.domain.length(a);
  for (const Body& b : scene_.bodies) {
    area -= scene_.domain.dim == 2 ? M_PI * b.radius * b.radius
                                   : 4.0 / 3.0 * M_PI * std::pow(b.radius, 3);
  }
  m["fluid_volume_ratio"] = volume / area;
  // Exact bookkeeping: what came in, went out or was lost against the fluid count.
  m["particle_count_imbalance"] =
      static_cast<double>(s.initial_count + inflow_ - outflow_ - backflow_ - s.lost - fluid);
}

void OpenBoundaries::add_diagnostics(const System& s,
                                     std::vector<std::pair<std::string, double>>& d) const {
  d.push_back({"fluid_particles", static_cast<double>(fluid_count(s))});
  d.push_back({"particles_inflow", static_cast<double>(inflow_)});
  d.push_back({"particles_outflow", static_cast<double>(outflow_)});
}

void OpenBoundaries::save(Checkpoint& c) const {
  const std::vector<double> counts = {
      static_cast<double>(inflow_),  static_cast<double>(outflow_), static_cast<double>(backflow_),
      static_cast<double>(removed_), static_cast<double>(next_id_), static_cast<double>(retired_)};
  c.write("sph/open_counts", std::span<const double>(counts));
}

void OpenBoundaries::load(const Checkpoint& c) {
  const std::vector<double> v = c.array("sph/open_counts");
  inflow_ = std::lround(v.at(0));
  outflow_ = std::lround(v.at(1));
  backflow_ = std::lround(v.at(2));
  removed_ = std::lround(v.at(3));
  next_id_ = std::lround(v.at(4));
  retired_ = std::lround(v.at(5));
}

}  // namespace parallax::sph
