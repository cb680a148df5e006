#pragma once
// The energy budget of a decaying periodic flow from its monitor (t, kinetic_energy, enstrophy),
// and Brachet's 3D Taylor–Green vortex at Re = 1600 judged against the 512^3 pseudo-spectral DNS
// of the International Workshop on High-Order CFD Methods
// (validation/reference/tgv_re1600_spectral512.csv). One formula for every solver: the dissipation
// rate is -dE/dt of the monitored energy, as the workshop defines it, never a solver's own
// estimate. A metric that cannot be computed is NaN.
#include <vector>

#include "core/monitor.h"
#include "core/scene.h"
#include "core/solver.h"

namespace parallax {

// Linear interpolation of the series x(t) at `at`; NaN outside [t.front(), t.back()].
double interpolate(const std::vector<double>& t, const std::vector<double>& x, double at);

// -dx/dt at the interior samples by the three-point formula on a non-uniform grid (second order),
// skipping repeated times: `t` returns the times it is given at.
struct Rate {
  std::vector<double> t, value;
};
Rate decay_rate(const std::vector<double>& t, const std::vector<double>& x);

// The largest sample, refined by the parabola through it and its two neighbours (the sample
// itself at either end of the series). NaN when the series is empty or holds a NaN.
struct Peak {
  double time = NAN, value = NAN;
};
Peak series_peak(const std::vector<double>& t, const std::vector<double>& x);

// The share of the energy lost over the run that viscosity (2 nu Z, trapezoidal in time) does not
// account for: numerical_dissipation_fraction.
void numerical_dissipation(const Scene& scene, const MonitorLog& log, Metrics& m);

// The Taylor–Green vortex at Re = 1600 against the DNS, over the times both cover (t <= 20):
//   dissipation_peak, dissipation_peak_time: the run's largest -dE/dt and when;
//   dissipation_peak_error: |peak - DNS peak| / DNS peak; dissipation_peak_time_error: |t - t_DNS|;
//   dissipation_error_max: max |eps - eps_DNS| over the monitor's times, over the DNS peak;
//   energy_error_max: max |E - E_DNS| / E_DNS(0); enstrophy_error_laminar: max |Z - Z_DNS| / Z_DNS
//   over t <= 3, the laminar start where a resolved scheme converges at its order;
//   kinetic_energy_at_t5: E(5) (per unit mass and
//   volume, what the cross checks compare);
//   numerical_dissipation_at_peak: 1 - 2 nu Z / eps at the dissipation peak, the share of the decay
//   there that is the scheme's rather than viscosity's.
void taylor_green_3d_dissipation(const Scene& scene, const MonitorLog& log, Metrics& m);

}  // namespace parallax
