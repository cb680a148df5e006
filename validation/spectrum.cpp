#include "validation/spectrum.h"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <fstream>
#include <memory>
#include <numbers>

#include "core/metric_names.h"
#include "core/parallel.h"
#include "validation/reference_data.h"

namespace parallax {

namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// |u^|^2 of one velocity component on an n^dim grid, summed into shells of width dk of |k|
// (k_a = 2 pi m_a / L_a); shells[0] is the mean.
void add_component(const std::vector<double>& field, int dim, int n, const Domain& d, double dk,
                   std::vector<double>& shells) {
  const long points = dim == 3 ? static_cast<long>(n) * n * n : static_cast<long>(n) * n;
  const int nc = n / 2 + 1;
  const long modes = points / n * nc;
  std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * points)));
  std::unique_ptr<fftw_complex, FftwFree> out(
      static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * modes)));
  const int sizes[3] = {n, n, n};
  fftw_plan plan = fftw_plan_dft_r2c(dim, sizes, in.get(), out.get(), FFTW_ESTIMATE);
  std::copy(field.begin(), field.end(), in.get());
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  const double norm = 1.0 / static_cast<double>(points), two_pi = 2.0 * std::numbers::pi;
  const int nz = dim == 3 ? n : 1;
  for (int l = 0; l < nz; ++l) {
    const double kz = dim == 3 ? two_pi * (l <= n / 2 ? l : l - n) / d.length(2) : 0.0;
    for (int j = 0; j < n; ++j) {
      const double ky = two_pi * (j <= n / 2 ? j : j - n) / d.length(1);
      for (int i = 0; i < nc; ++i) {
        // The r2c output holds half the modes: every kx but 0 and the Nyquist one stands for
        // itself and its mirror image.
        const double weight = (i == 0 || (n % 2 == 0 && i == n / 2)) ? 1.0 : 2.0;
        const long q = (static_cast<long>(l) * n + j) * nc + i;
        const std::complex<double> c(out.get()[q][0], out.get()[q][1]);
        const double kx = two_pi * i / d.length(0);
        const double k = std::sqrt(kx * kx + ky * ky + kz * kz);
        const auto shell = static_cast<std::size_t>(std::lround(k / dk));
        if (shell >= shells.size()) shells.resize(shell + 1, 0.0);
        shells[shell] += 0.5 * weight * std::norm(c * norm);
      }
    }
  }
}

bool periodic_box(const Domain& d) {
  for (int a = 0; a < d.dim; ++a) {
    if (!d.periodic(a)) return false;
  }
  return true;
}

// The solver's own grid is the n^dim sample grid.
bool own_grid(const Domain& d, const ResolutionInfo& r, int n) {
  if (static_cast<int>(r.cells.size()) < d.dim) return false;
  for (int a = 0; a < d.dim; ++a) {
    if (r.cells[a] != n) return false;
  }
  return true;
}

}  // namespace

double Spectrum::total() const {
  double sum = mean_flow_energy;
  for (double e : energy) sum += e;
  return sum;
}

ParsevalCheck check_parseval(double spectrum_energy, double field_energy, double tolerance) {
  ParsevalCheck c;
  const double scale = std::abs(field_energy);
  c.relative_difference = scale > 0.0 ? std::abs(spectrum_energy - field_energy) / scale
                                      : std::abs(spectrum_energy - field_energy);
  c.ok = c.relative_difference <= tolerance;  // false for NaN
  c.message = c.ok ? fmt::format(
                         "Parseval checked: the spectrum's energy {:.10g} equals the sampled "
                         "field's {:.10g} (relative difference {:.2g} <= {:.0e})",
                         spectrum_energy, field_energy, c.relative_difference, tolerance)
                   : fmt::format(
                         "Parseval VIOLATED: the spectrum's energy {:.10g} differs from the "
                         "sampled field's {:.10g} by {:.3g} relative (tolerance {:.0e})",
                         spectrum_energy, field_energy, c.relative_difference, tolerance);
  return c;
}

ParsevalCheck check_parseval(const Spectrum& s, double tolerance) {
  return check_parseval(s.total(), s.field_energy, tolerance);
}

int spectrum_grid(const Scene& scene, const Solver& solver) {
  if (scene.monitor.spectrum <= 0) return 0;
  const Domain& d = scene.domain;
  const ResolutionInfo r = solver.resolution();
  if (solver.staggering() && periodic_box(d) && !r.cells.empty() && own_grid(d, r, r.cells[0])) {
    return static_cast<int>(r.cells[0]);
  }
  return scene.monitor.spectrum;
}

Spectrum energy_spectrum(const Scene& scene, const Solver& solver, int n) {
  const Domain& d = scene.domain;
  const int dim = d.dim;
  // Each component where the solver stores it when its own grid is the sample grid (a shift of
  // a periodic sample grid changes only the phases); else all at the cell centres.
  std::array<Vec, 3> at;
  at.fill(Vec::Constant(0.5));
  const auto own = solver.staggering();
  const bool same_grid = own && periodic_box(d) && own_grid(d, solver.resolution(), n);
  if (same_grid) at = *own;
  const int nz = dim == 3 ? n : 1;
  const std::size_t count = static_cast<std::size_t>(n) * n * nz;
  auto index = [n](int i, int j, int l) { return (static_cast<std::size_t>(l) * n + j) * n + i; };
  std::vector<Vec> u(count);
  for (int c = 0; c < (same_grid ? dim : 1); ++c) {
    std::vector<Vec> points;
    points.reserve(count);
    for (int l = 0; l < nz; ++l) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          points.emplace_back(d.lo[0] + (i + at[c][0]) * d.length(0) / n,
                              d.lo[1] + (j + at[c][1]) * d.length(1) / n,
                              dim == 3 ? d.lo[2] + (l + at[c][2]) * d.length(2) / n : 0.0);
        }
      }
    }
    std::vector<Vec> sampled(points.size());
    solver.sample_velocity(points, sampled);
    for (std::size_t p = 0; p < u.size(); ++p) {
      if (!same_grid) {
        u[p] = sampled[p];
      } else {
        u[p][c] = sampled[p][c];
        if (!sampled[p].allFinite()) u[p] = Vec::Constant(NAN);
      }
    }
  }
  Spectrum s;
  s.windowed = !periodic_box(d);
  std::array<std::vector<double>, 3> components;
  for (int c = 0; c < dim; ++c) components[c].assign(count, 0.0);
  double w2 = 0.0, raw = 0.0, windowed = 0.0;
  const double pi = std::numbers::pi;
  for (int l = 0; l < nz; ++l) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const std::size_t p = index(i, j, l);
        double w = 1.0;
        if (s.windowed) {
          w = std::sin(pi * (i + 0.5) / n) * std::sin(pi * (j + 0.5) / n);
          if (dim == 3) w *= std::sin(pi * (l + 0.5) / n);
        }
        const bool fluid = u[p].allFinite();
        w2 += w * w;
        for (int c = 0; c < dim; ++c) {
          const double v = fluid ? u[p][c] : 0.0;
          raw += 0.5 * v * v;
          components[c][p] = w * v;
          windowed += 0.5 * w * w * v * v;
        }
      }
    }
  }
  s.window_energy_factor = w2 / static_cast<double>(count);
  s.unwindowed_energy = raw / static_cast<double>(count);
  s.field_energy = windowed / static_cast<double>(count);
  double longest = 0.0;
  for (int a = 0; a < dim; ++a) longest = std::max(longest, d.length(a));
  s.shell_width = 2.0 * pi / longest;
  std::vector<double> shells(1, 0.0);
  for (int c = 0; c < dim; ++c) add_component(components[c], dim, n, d, s.shell_width, shells);
  s.mean_flow_energy = shells[0];
  for (std::size_t m = 1; m < shells.size(); ++m) {
    s.k.push_back(s.shell_width * static_cast<double>(m));
    s.energy.push_back(shells[m]);
  }
  return s;
}

std::string spectrum_file(double t) {
  return fmt::format("spectrum_t{:g}.csv", t);
}

ParsevalCheck write_spectrum(const std::filesystem::path& csv, const Spectrum& s, double time) {
  const ParsevalCheck check = check_parseval(s);
  if (!is_root()) return check;
  std::ofstream out(csv);
  out << fmt::format(
      "# kinetic-energy spectrum at t = {:.10g} s; shells of |k| of width dk = 2 pi / (the "
      "longest box side) = "
      "{:.10g} rad/m, row k = m dk holding (m - 1/2) dk <= |k| < (m + 1/2) dk; the mean flow "
      "(k = 0) holds {:.10g} m^2/s^2\n",
      time, s.shell_width, s.mean_flow_energy);
  if (s.windowed) {
    out << fmt::format(
        "# Hann-windowed (the box is not periodic): E is the spectrum of the windowed field w u, "
        "its energy the windowed field's <|w u|^2>/2 = {:.10g}; window energy factor <w^2> = "
        "{:.10g}; the unwindowed field's <|u|^2>/2 = {:.10g}\n",
        s.field_energy, s.window_energy_factor, s.unwindowed_energy);
  }
  out << "# " << check.message << "\n";
  out << "k,E\n";
  for (std::size_t m = 0; m < s.k.size(); ++m)
    out << fmt::format("{:.10g},{:.10g}\n", s.k[m], s.energy[m]);
  return check;
}

double compare_spectra(const std::string& metric, const std::filesystem::path& run, double h_run,
                       const std::filesystem::path& reference, double h_reference) {
  const auto [base, t] = split_spectrum_time(metric);
  const bool departure = base == "spectrum_departure_wavenumber";
  if (!departure && base != "spectrum_error") return NAN;
  const std::string file = std::isnan(t) ? std::string("spectrum.csv") : spectrum_file(t);
  const auto a = run / file, b = reference / file;
  if (!std::filesystem::exists(a) || !std::filesystem::exists(b)) return NAN;
  const Table ta = read_table(a), tb = read_table(b);
  const auto ka = ta.column("k"), ea = ta.column("E"), kb = tb.column("k"), eb = tb.column("E");
  const double k_limit =
      departure ? std::numbers::pi / h_run : std::numbers::pi / std::max(h_run, h_reference) / 3.0;
  // Shells that hold round-off only in both spectra (below 1e-12 of the reference's fullest, the
  // floor of the dealiased modes: the modes a flow's symmetry keeps empty, the 3D Taylor–Green
  // vortex's |k| = 1) compare no energy and are left out.
  double fullest = 0.0;
  for (double e : eb) fullest = std::max(fullest, e);
  const double floor = 1e-12 * fullest;
  double worst = 0.0;
  int compared = 0;
  for (std::size_t m = 0; m < ka.size() && ka[m] <= k_limit * (1 + 1e-12); ++m) {
    if (m >= kb.size() || std::abs(ka[m] - kb[m]) > 1e-9 * kb[m]) return NAN;
    if (std::abs(ea[m]) < floor && std::abs(eb[m]) < floor) continue;
    if (!(ea[m] > 0.0) || !(eb[m] > 0.0)) return NAN;
    const double d = std::abs(std::log(ea[m] / eb[m]));
    if (departure && d > std::log(2.0)) return ka[m];
    worst = std::max(worst, d);
    ++compared;
  }
  if (compared == 0) return NAN;
  return departure ? k_limit : worst;
}

}  // namespace parallax
