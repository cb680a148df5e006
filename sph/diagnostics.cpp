#include "sph/diagnostics.h"

#include <cmath>

#include "core/analytic/hydrostatic.h"
#include "sph/shifting.h"
#include "sph/system_limits.h"

namespace parallax::sph {

FluidSummary summarize(const System& s) {
  const FluidParticles& f = s.fluid;
  const long n = f.size();
  const int dim = s.dim();
  const double rho0 = s.settings.rho0;
  double energy = 0.0, u2 = 0.0, drho = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : energy) reduction(max : u2, drho) \
    if (n >= parallel_from)
  for (long i = 0; i < n; ++i) {
    double ui = 0.0;
    for (int a = 0; a < dim; ++a) ui += f.u[a][i] * f.u[a][i];
    energy += 0.5 * f.mass[i] * ui;
    u2 = std::max(u2, ui);
    drho = std::max(drho, std::abs(f.rho[i] / rho0 - 1.0));
  }
  return {energy, std::sqrt(u2), drho};
}

double front_position(const System& s, const Scene& scene) {
  const FluidParticles& f = s.fluid;
  const double floor = scene.domain.lo[1], reach = s.settings.support();
  double front = -INFINITY;
  for (long i = 0; i < f.size(); ++i) {
    if (f.x[1][i] - floor < reach) front = std::max(front, f.x[0][i]);
  }
  return front + 0.5 * s.settings.dx;
}

std::optional<double> surface_elevation(const System& s, const Interactions& interactions,
                                        double x) {
  const FluidParticles& f = s.fluid;
  const double reach = s.settings.support();
  const double period = s.periodic(0) ? s.region_hi()[0] - s.region_lo()[0] : 0.0;
  double top = -INFINITY;
  for (long i = 0; i < f.size(); ++i) {
    double dx = f.x[0][i] - x;
    if (period > 0.0) dx -= period * std::round(dx / period);
    if (std::abs(dx) < reach) top = std::max(top, f.x[1][i]);
  }
  if (!std::isfinite(top)) return std::nullopt;
  // C(x, top + reach) = 0: bisect C - 1/2 on [top - reach, top + reach].
  auto excess = [&](double y) { return interactions.fluid_fraction(s, Vec(x, y, 0.0)) - 0.5; };
  double lo = top - reach, hi = top + reach;
  if (excess(lo) < 0.0) return top;
  for (int it = 0; it < 50 && hi - lo > 1e-9 * reach; ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) >= 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double pressure_profile_error(const System& s, const Scene& scene) {
  const Hydrostatic exact = Hydrostatic::from_scene(scene);
  const FluidParticles& f = s.fluid;
  const double surface = scene.domain.lo[1] + exact.depth(), reach = s.settings.support();
  double err = 0.0, norm = 0.0;
  for (long i = 0; i < f.size(); ++i) {
    if (surface - f.x[1][i] <= reach) continue;
    const Vec x(f.x[0][i], f.x[1][i], f.x[2][i]);
    const double p = s.eos.pressure(f.rho[i]), pe = exact.pressure(x, s.time);
    err += (p - pe) * (p - pe);
    norm += pe * pe;
  }
  return norm > 0.0 ? std::sqrt(err / norm) : NAN;
}

long free_surface_particles(const System& s) {
  const double threshold = free_surface_threshold(s.dim());
  long count = 0;
  for (double d : s.fluid.div_r) count += d < threshold ? 1 : 0;
  return count;
}

long particles_outside_box(const System& s, const Scene& scene) {
  const Domain& d = scene.domain;
  long count = 0;
  for (long i = 0; i < s.fluid.size(); ++i) {
    bool out = false;
    for (int a = 0; a < s.dim(); ++a) {
      const double x = s.fluid.x[a][i];
      out = out || (!s.periodic(a) && (x < d.lo[a] || x > d.hi[a]));
    }
    count += out ? 1 : 0;
  }
  return count;
}

}  // namespace parallax::sph
