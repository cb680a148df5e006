#include "validation/dissipation.h"

#include <algorithm>
#include <cmath>

#include "core/nan_max.h"
#include "core/scales.h"
#include "validation/reference_data.h"

namespace parallax {

double interpolate(const std::vector<double>& t, const std::vector<double>& x, double at) {
  if (t.empty() || at < t.front() || at > t.back()) return NAN;
  const auto it = std::lower_bound(t.begin(), t.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  if (i == 0) return x[0];
  const double w = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return (1 - w) * x[i - 1] + w * x[i];
}

Rate decay_rate(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> ts, xs;
  for (std::size_t i = 0; i < t.size() && i < x.size(); ++i) {
    if (!ts.empty() && !(t[i] > ts.back())) continue;
    ts.push_back(t[i]);
    xs.push_back(x[i]);
  }
  Rate r;
  for (std::size_t i = 1; i + 1 < ts.size(); ++i) {
    const double h1 = ts[i] - ts[i - 1], h2 = ts[i + 1] - ts[i];
    const double dx = (h1 * h1 * xs[i + 1] - h2 * h2 * xs[i - 1] + (h2 * h2 - h1 * h1) * xs[i]) /
                      (h1 * h2 * (h1 + h2));
    r.t.push_back(ts[i]);
    r.value.push_back(-dx);
  }
  return r;
}

Peak series_peak(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = std::min(t.size(), x.size());
  if (n == 0) return {};
  std::size_t best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(t[i])) return {};
    if (x[i] > x[best]) best = i;
  }
  if (best == 0 || best + 1 == n) return {t[best], x[best]};
  // The parabola through (t_{i-1}, x_{i-1}), (t_i, x_i), (t_{i+1}, x_{i+1}) in Newton's form.
  const double t0 = t[best - 1], t1 = t[best], t2 = t[best + 1];
  const double d01 = (x[best] - x[best - 1]) / (t1 - t0), d12 = (x[best + 1] - x[best]) / (t2 - t1);
  const double c = (d12 - d01) / (t2 - t0);  // x = x_{i-1} + d01 (s - t0) + c (s - t0)(s - t1)
  if (!(c < 0.0)) return {t1, x[best]};
  const double s = 0.5 * (t0 + t1) - 0.5 * d01 / c;
  return {s, x[best - 1] + d01 * (s - t0) + c * (s - t0) * (s - t1)};
}

void numerical_dissipation(const Scene& s, const MonitorLog& log, Metrics& m) {
  const auto t = log.column("t"), e = log.column("kinetic_energy"), z = log.column("enstrophy");
  const double mass = fluid_volume(s) * s.fluid.density;
  const double nu = s.fluid.viscosity.value_or(0.0);
  double viscous = 0.0;
  for (std::size_t i = 1; i < z.size() && i < t.size(); ++i) {
    viscous += 0.5 * (t[i] - t[i - 1]) * 2.0 * nu * (z[i] + z[i - 1]);
  }
  const double lost = e.size() >= 2 ? (e.front() - e.back()) / mass : NAN;
  m["numerical_dissipation_fraction"] = z.size() >= 2 && lost != 0.0 ? 1.0 - viscous / lost : NAN;
}

void taylor_green_3d_dissipation(const Scene& s, const MonitorLog& log, Metrics& m) {
  const Table dns = read_table(reference_dir() / "tgv_re1600_spectral512.csv");
  const auto t_ref = dns.column("t"), e_ref = dns.column("energy");
  const auto eps_ref = dns.column("dissipation_rate");
  const Peak ref = series_peak(t_ref, eps_ref);

  const auto t = log.column("t"), big_e = log.column("kinetic_energy"), z = log.column("enstrophy");
  const double mass = fluid_volume(s) * s.fluid.density;
  std::vector<double> e;
  for (double v : big_e) e.push_back(v / mass);
  const Rate eps = decay_rate(t, e);
  const double end = std::min(t.empty() ? 0.0 : t.back(), t_ref.back());
  std::vector<double> te, ee;  // the rate over the DNS's span
  for (std::size_t i = 0; i < eps.t.size(); ++i) {
    if (eps.t[i] <= end) te.push_back(eps.t[i]), ee.push_back(eps.value[i]);
  }
  // The run must reach past the DNS peak for its own peak to mean anything.
  const Peak p = te.empty() || te.back() < ref.time ? Peak{} : series_peak(te, ee);
  m["dissipation_peak"] = p.value;
  m["dissipation_peak_time"] = p.time;
  m["dissipation_peak_error"] = std::abs(p.value - ref.value) / ref.value;
  m["dissipation_peak_time_error"] = std::abs(p.time - ref.time);

  double worst = te.empty() ? NAN : 0.0;
  for (std::size_t i = 0; i < te.size(); ++i) {
    worst = max_or_nan(worst, std::abs(ee[i] - interpolate(t_ref, eps_ref, te[i])) / ref.value);
  }
  m["dissipation_error_max"] = worst;

  double energy = t.empty() ? NAN : 0.0;
  for (std::size_t i = 0; i < t.size() && i < e.size() && t[i] <= end; ++i) {
    energy = max_or_nan(energy, std::abs(e[i] - interpolate(t_ref, e_ref, t[i])) / e_ref.front());
  }
  m["energy_error_max"] = energy;
  // The laminar start (t <= 3), where a resolved solver converges at its order: the enstrophy.
  const auto z_ref = dns.column("enstrophy");
  double laminar = z.empty() || t.empty() || t.back() < 3.0 ? NAN : 0.0;
  for (std::size_t i = 0; i < t.size() && i < z.size() && t[i] <= 3.0; ++i) {
    const double zr = interpolate(t_ref, z_ref, t[i]);
    laminar = max_or_nan(laminar, std::abs(z[i] - zr) / zr);
  }
  m["enstrophy_error_laminar"] = laminar;
  m["kinetic_energy_at_t5"] = interpolate(t, e, 5.0);

  // 2 nu Z at the sample nearest the peak against the rate there.
  double share = NAN;
  if (std::isfinite(p.time) && !z.empty()) {
    std::size_t at = 0;
    for (std::size_t i = 0; i < eps.t.size(); ++i) {
      if (std::abs(eps.t[i] - p.time) < std::abs(eps.t[at] - p.time)) at = i;
    }
    const double zi = interpolate(t, z, eps.t[at]);
    share = 1.0 - 2.0 * s.fluid.viscosity.value_or(0.0) * zi / eps.value[at];
  }
  m["numerical_dissipation_at_peak"] = share;
}

}  // namespace parallax
