#include "sph/system.h"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <stdexcept>

#include "core/errors.h"

namespace parallax::sph {

System::System(const Settings& s, const Vec& region_lo, const Vec& region_hi,
               std::array<bool, 3> periodic)
    : settings(s),
      eos(s.rho0, s.c0),
      lo_(region_lo),
      hi_(region_hi),
      keep_lo_(region_lo),
      keep_hi_(region_hi),
      box_lo_(region_lo),
      box_hi_(region_hi),
      periodic_(periodic) {
  grid = CellGrid(s.dim, region_lo, region_hi, s.support() * (1.0 + s.skin), periodic);
}

void System::sort_fluid() {
  const double t0 = omp_get_wtime();
  const long n = fluid.size();
  for (int a = 0; a < dim(); ++a) {
    if (!periodic_[a]) continue;
    const double lo = lo_[a], hi = hi_[a], length = hi - lo;
    double* x = fluid.x[a].data();
#pragma omp parallel for schedule(static) if (n >= parallel_from)
    for (long i = 0; i < n; ++i) {
      if (x[i] < lo) x[i] += length;
      if (x[i] >= hi) x[i] -= length;
    }
  }
  const std::vector<int> order = fluid_cells.sort(grid, fluid.x, n);
  bool identity = true;
  for (long i = 0; i < n && identity; ++i) identity = order[i] == i;
  if (!identity) fluid.permute(order);
  for (int a = 0; a < 3; ++a) fluid.x_build[a] = fluid.x[a];
  ++profile.sorts;
  profile.neighbours += omp_get_wtime() - t0;
}

void System::sort_walls() {
  const std::vector<int> order = wall_cells.sort(grid, walls.x, walls.size());
  walls.permute(order);
}

void System::restore_cells() {
  const std::vector<int> order = fluid_cells.sort(grid, fluid.x_build, fluid.size());
  for (long i = 0; i < fluid.size(); ++i) {
    if (order[i] != i) throw std::logic_error("sph checkpoint: particles not in cell order");
  }
}

void System::after_drift() {
  bool changed = false;
  for (const auto& hook : drift_hooks) changed = hook(*this) || changed;
  const double t0 = omp_get_wtime();
  const long n = fluid.size();
  // Branch-free: a periodic axis has no bounds, and NaN fails every comparison.
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = periodic_[a] ? -INFINITY : keep_lo_[a];
    hi[a] = periodic_[a] ? INFINITY : keep_hi_[a];
  }
  const double *x = fluid.x[0].data(), *y = fluid.x[1].data(), *z = fluid.x[2].data();
  const double *bx = fluid.x_build[0].data(), *by = fluid.x_build[1].data();
  const double* bz = fluid.x_build[2].data();
  long leaving = 0;
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : leaving) reduction(max : moved2) \
    if (n >= parallel_from)
  for (long i = 0; i < n; ++i) {
    const double dx = x[i] - bx[i], dy = y[i] - by[i], dz = z[i] - bz[i];
    moved2 = std::max(moved2, dx * dx + dy * dy + dz * dz);
    const bool inside = x[i] >= lo[0] && x[i] <= hi[0] && y[i] >= lo[1] && y[i] <= hi[1] &&
                        z[i] >= lo[2] && z[i] <= hi[2];
    leaving += inside ? 0 : 1;
  }
  profile.neighbours += omp_get_wtime() - t0;
  if (changed && leaving == 0) {
    sort_fluid();
    return;
  }
  after_drift(moved2, leaving);
}

void System::after_drift(double moved2, long leaving) {
  const double half_skin = 0.5 * settings.skin * settings.support();
  if (leaving > 0) {
    const long n = fluid.size();
    std::vector<char> out(n, 0);
    for (long i = 0; i < n; ++i) out[i] = escape(i) != inside ? 1 : 0;
    drop_lost(out, leaving);
  } else if (moved2 > half_skin * half_skin) {
    sort_fluid();
  }
}

void System::measure_maxima() {
  const long n = fluid.size();
  const double *ux = fluid.u[0].data(), *uy = fluid.u[1].data(), *uz = fluid.u[2].data();
  const double *fx = fluid.force[0].data(), *fy = fluid.force[1].data();
  const double *fz = fluid.force[2].data(), *rho = fluid.rho.data();
  double u2 = 0.0, f2 = 0.0, rho_max = settings.rho0;
#pragma omp parallel for schedule(static) reduction(max : u2, f2, rho_max) if (n >= parallel_from)
  for (long i = 0; i < n; ++i) {
    u2 = std::max(u2, ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i]);
    f2 = std::max(f2, fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i]);
    rho_max = std::max(rho_max, rho[i]);
  }
  maxima = {u2, f2, rho_max};
}

void System::set_escape_bounds(const Vec& keep_lo, const Vec& keep_hi, const Vec& box_lo,
                               const Vec& box_hi) {
  keep_lo_ = keep_lo;
  keep_hi_ = keep_hi;
  box_lo_ = box_lo;
  box_hi_ = box_hi;
}

bool System::over_a_wall(long i, int lost_axis) const {
  const double reach = settings.support();
  for (int b = 0; b < dim(); ++b) {
    if (b == lost_axis) continue;
    const double x = fluid.x[b][i];
    if (keep_hi_[b] == INFINITY && x >= box_hi_[b] - reach) return true;
    if (keep_lo_[b] == -INFINITY && x <= box_lo_[b] + reach) return true;
  }
  return false;
}

int System::escape(long i) const {
  for (int a = 0; a < dim(); ++a) {
    if (!std::isfinite(fluid.x[a][i])) return not_finite;
  }
  for (int a = 0; a < dim(); ++a) {
    const double x = fluid.x[a][i];
    if (periodic_[a]) continue;
    if (x < keep_lo_[a]) return 2 * a;
    if (x > keep_hi_[a]) return 2 * a + 1;
  }
  return inside;
}

void System::drop_lost(const std::vector<char>& out, long count) {
  const auto where = [&](long i) {
    std::string at = fmt::format("({:.4g}", fluid.x[0][i]);
    for (int a = 1; a < dim(); ++a) at += fmt::format(", {:.4g}", fluid.x[a][i]);
    return at + ") m";
  };
  const long leaked_before = lost - splashed_out;
  std::vector<std::string> leaks;  // leaked (not splashed out): each is logged, up to 10 in all
  for (long i = 0; i < fluid.size(); ++i) {
    if (!out[i]) continue;
    const int side = escape(i);
    if (side == inside) continue;
    if (side == not_finite) {
      ++lost_non_finite;
    } else if (over_a_wall(i, side / 2)) {
      ++lost_beyond[side];
      ++splashed_out;
    } else {
      ++lost_beyond[side];
      if (leaked_before + static_cast<long>(leaks.size()) < 10) leaks.push_back(where(i));
    }
  }
  lost += count;
  fluid.remove(out);
  for (const std::string& at : leaks) {
    fmt::print(stderr,
               "sph: t = {:.6g} s: a fluid particle left the domain at {}, not over the "
               "top of a wall\n",
               time, at);
  }
  if (lost > 0.01 * initial_count) {
    throw SolverUnstable(
        fmt::format("{} of {} fluid particles ({:.2g} %) have left the domain by "
                    "t = {:.6g} s (more than 1 %): {}; the flow splashed out of the "
                    "box or leaked through a wall",
                    lost, initial_count, 100.0 * lost / initial_count, time, lost_summary()));
  }
  // The first loss and every doubling of the count are logged: a bounded record of when.
  if (lost >= 2 * lost_logged_) {
    fmt::print(stderr, "sph: t = {:.6g} s: {} fluid particle(s) lost so far ({})\n", time, lost,
               lost_summary());
    lost_logged_ = std::max(lost, 1L);
  }
  sort_fluid();
}

std::string System::lost_summary() const {
  static const char axis[] = {'x', 'y', 'z'};
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  for (int side = 0; side < 6; ++side) {
    if (lost_beyond[side] == 0) continue;
    const int a = side / 2;
    const double bound = side % 2 ? keep_hi_[a] : keep_lo_[a];
    add(fmt::format("{} beyond {} {} {:.4g} m", lost_beyond[side], axis[a], side % 2 ? ">" : "<",
                    bound));
  }
  if (lost_non_finite > 0)
    add(fmt::format("{} with a position that is not finite", lost_non_finite));
  if (splashed_out > 0) add(fmt::format("{} of them over the top of a wall", splashed_out));
  return s.empty() ? "none" : s;
}

void System::equation_of_state() {
  const long n = fluid.size();
  const Tait e = eos;
  const double *rho = fluid.rho.data(), *m = fluid.mass.data();
  double *p = fluid.p.data(), *pr = fluid.p_over_rho2.data();
  double *inv = fluid.inv_rho.data(), *vol = fluid.volume.data();
  for_blocks(n, [=](long begin, long end) {
    for (long i = begin; i < end; ++i) {
      const double r = rho[i], pi = e.pressure(r), ir = 1.0 / r;
      p[i] = pi;
      pr[i] = pi * ir * ir;
      inv[i] = ir;
      vol[i] = m[i] * ir;
    }
  });
}

void System::hydrostatic_density() {
  const long n = fluid.size();
  const double* rho = fluid.rho.data();
  double* rho_dyn = fluid.rho_dynamic.data();
  const double* m = fluid.mass.data();
  double* vol = fluid.volume.data();
  if (!settings.hydrostatic_correction) {
#pragma omp parallel for schedule(static) if (n >= parallel_from)
    for (long i = 0; i < n; ++i) rho_dyn[i] = rho[i], vol[i] = m[i] / rho[i];
    return;
  }
  const Tait e = eos;
  const double rho0 = settings.rho0;
  const Vec& g = settings.acceleration;
  const Vec& o = hydrostatic_origin;
  const double *x = fluid.x[0].data(), *y = fluid.x[1].data(), *z = fluid.x[2].data();
  const double g0 = rho0 * g[0], g1 = rho0 * g[1], g2 = rho0 * g[2];
  const double o0 = o[0], o1 = o[1], o2 = o[2];
  for_blocks(n, [=](long begin, long end) {
    for (long i = begin; i < end; ++i) {
      const double p_h = g0 * (x[i] - o0) + g1 * (y[i] - o1) + g2 * (z[i] - o2);
      rho_dyn[i] = rho[i] - e.density(p_h);
      vol[i] = m[i] / rho[i];
    }
  });
}

}  // namespace parallax::sph
