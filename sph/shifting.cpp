#include "sph/shifting.h"

#include <omp.h>

#include <cmath>

namespace parallax::sph {

double free_surface_threshold(int dim) {
  return dim == 3 ? 2.75 : 1.5;
}

void Shifting::apply(System& s, const Interactions& interactions, double dt,
                     bool sums_ready) const {
  double t0 = omp_get_wtime();
  if (!sums_ready) {
    s.equation_of_state();  // V = m / rho at the current density
    interactions.concentration(s);
  }
  const double t1 = omp_get_wtime();
  s.profile.interactions += t1 - t0;
  FluidParticles& f = s.fluid;
  const long n = f.size();
  const int dim = s.dim();
  double speed2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : speed2) if (n >= parallel_from)
  for (long i = 0; i < n; ++i) {
    double u2 = 0.0;
    for (int a = 0; a < dim; ++a) u2 += f.u[a][i] * f.u[a][i];
    speed2 = std::max(speed2, u2);
  }
  const double k = -coefficient_ * s.settings.h * std::sqrt(speed2) * dt;
  const double surface = free_surface_threshold(dim);
  // Open-boundary buffer particles (zone > 0) keep their lattice (sph/open_boundaries.h).
  const auto zone_column = f.extra.find("zone");
  const double* zone = zone_column == f.extra.end() ? nullptr : zone_column->second.data();
#pragma omp parallel for schedule(static) if (n >= parallel_from)
  for (long i = 0; i < n; ++i) {
    if (zone && zone[i] != 0.0) continue;
    double gc2 = 0.0, dr[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; ++a) gc2 += f.grad_c[a][i] * f.grad_c[a][i];
    for (int a = 0; a < dim; ++a) dr[a] = k * f.grad_c[a][i];
    if (f.div_r[i] < surface && gc2 > 0.0) {
      double normal = 0.0;  // dr . grad C / |grad C|^2: the part along the surface normal
      for (int a = 0; a < dim; ++a) normal += dr[a] * f.grad_c[a][i];
      for (int a = 0; a < dim; ++a) dr[a] -= normal / gc2 * f.grad_c[a][i];
    }
    for (int a = 0; a < dim; ++a) f.x[a][i] += dr[a];
  }
  s.profile.integration += omp_get_wtime() - t1;
  s.after_drift();
}

}  // namespace parallax::sph
