// Energy spectra on a common grid: Parseval's identity and the shell of a single Fourier mode, on
// square and non-square boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "validation/registry.h"
#include "validation/spectrum.h"

namespace parallax {
namespace {

Scene taylor_green(double wavelength) {
  const std::string text =
      "name: tg\nfluid: {density: 1.0, viscosity: 0.01}\n"
      "domain: {box: [[0, 0], [1, 1]], left: periodic, right: periodic, "
      "bottom: periodic, top: periodic}\n"
      "initial: {taylor_green: {velocity: 2.0, wavelength: " +
      std::to_string(wavelength) +
      "}}\ntime: {end: 1.0}\nsolvers: {exact: {levels: [{cells: [8, 8]}]}}\n";
  return parse_scene(text, "tg.yaml", {}, solver_schemas());
}

TEST(Spectrum, SingleModeLandsInItsShellAndKeepsParseval) {
  for (double wavelength : {1.0, 0.25}) {
    const Scene s = taylor_green(wavelength);
    auto exact = make_solver("exact");
    exact->start(s, s.level("exact", 0));
    const Spectrum sp = energy_spectrum(s, *exact, 64);
    double total = 0.0;
    for (double e : sp.energy) total += e;
    // <|u|^2>/2 of the vortex is U^2 / 4.
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NEAR(sp.field_energy, 1.0, 1e-12);
    EXPECT_TRUE(check_parseval(sp).ok) << check_parseval(sp).message;
    EXPECT_FALSE(sp.windowed);
    // |k| = sqrt(2) k0 with k0 = 2 pi / wavelength: the shell round(sqrt(2) / wavelength).
    const std::size_t shell =
        static_cast<std::size_t>(std::lround(std::sqrt(2.0) / wavelength)) - 1;
    EXPECT_NEAR(sp.energy[shell], 1.0, 1e-12) << "wavelength " << wavelength;
    EXPECT_NEAR(sp.k[shell], 2 * std::numbers::pi * (shell + 1), 1e-12);
  }
}

// A solver that only samples a given velocity field: the spectrum's input, nothing else.
class FieldSolver : public Solver {
 public:
  explicit FieldSolver(std::function<Vec(const Vec&)> u) : u_(std::move(u)) {}
  std::string_view name() const override { return "field"; }
  Support supports(const Scene&) const override { return Support::yes(); }
  std::vector<Term> terms(const Scene&) const override { return {}; }
  std::vector<StabilityBound> bounds(const Scene&, const Resolution&) const override { return {}; }
  void start(const Scene&, const Resolution&) override {}
  double time() const override { return 0.0; }
  double stable_dt() const override { return 1.0; }
  void advance(double) override {}
  Diagnostics diagnostics() const override { return {}; }
  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override {
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = u_(points[i]);
  }
  ResolutionInfo resolution() const override { return {}; }
  Metrics metrics() const override { return {}; }
  void write(Output&) const override {}
  void save(Checkpoint&) const override {}
  void load(const Checkpoint&) override {}

 private:
  std::function<Vec(const Vec&)> u_;
};

Scene periodic_box(double lx, double ly) {
  Scene s;
  s.domain.hi = Vec(lx, ly, 0.0);
  for (auto& side : s.domain.sides) side.kind = BoundaryKind::periodic;
  return s;
}

double shell_energy(const Spectrum& sp, double k) {
  for (std::size_t m = 0; m < sp.k.size(); ++m) {
    if (std::abs(sp.k[m] - k) < 0.5 * sp.shell_width) return sp.energy[m];
  }
  return NAN;
}

// Lx = 2, Ly = 1: shells of width 2 pi / 2 = pi. A mode of kx = 2 (2 pi / 2) = 2 pi, ky = 0 and
// one of kx = 0, ky = 2 pi have the same |k| = 2 pi, shell 2; binned by index (i, j) = (2, 0)
// and (0, 1) they would fall in shells 2 and 1.
TEST(Spectrum, NonSquareBoxBinsByPhysicalWavenumber) {
  const Scene s = periodic_box(2.0, 1.0);
  const double two_pi = 2.0 * std::numbers::pi;
  for (const bool along_y : {false, true}) {
    FieldSolver field([&](const Vec& x) {
      // u = (0, sin 2 pi x) or (sin 2 pi y, 0): energy <|u|^2>/2 = 1/4.
      return along_y ? Vec(std::sin(two_pi * x[1]), 0.0, 0.0)
                     : Vec(0.0, std::sin(two_pi * x[0]), 0.0);
    });
    const Spectrum sp = energy_spectrum(s, field, 32);
    EXPECT_NEAR(sp.shell_width, std::numbers::pi, 1e-14);
    EXPECT_NEAR(shell_energy(sp, two_pi), 0.25, 1e-12) << (along_y ? "ky" : "kx");
    EXPECT_NEAR(sp.total(), 0.25, 1e-12);
    EXPECT_NEAR(shell_energy(sp, std::numbers::pi), 0.0, 1e-12);
  }
  // A mode of kx = ky = 2 pi: |k| = 2 pi sqrt 2 = 8.89, in shell round(2 sqrt 2) = 3.
  FieldSolver diagonal([&](const Vec& x) {
    return Vec(std::sin(two_pi * x[0]) * std::sin(two_pi * x[1]), 0.0, 0.0);
  });
  const Spectrum sp = energy_spectrum(s, diagonal, 32);
  EXPECT_NEAR(shell_energy(sp, 3 * std::numbers::pi), 0.125, 1e-12);
}

// A random field on a periodic non-square box: the spectrum's energy, mean flow included, is the
// field's to round-off; a total that is not is reported as a violation.
TEST(Spectrum, ParsevalHoldsOnARandomPeriodicFieldAndAViolationIsReported) {
  const Scene s = periodic_box(3.0, 1.0);
  const int n = 24;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Vec> table(static_cast<std::size_t>(n) * n);
  for (Vec& v : table) v = Vec(value(random), value(random), 0.0);
  FieldSolver field([&](const Vec& x) {
    const int i = static_cast<int>(x[0] / 3.0 * n), j = static_cast<int>(x[1] * n);
    return table[static_cast<std::size_t>(j) * n + i];
  });
  const Spectrum sp = energy_spectrum(s, field, n);
  EXPECT_GT(sp.mean_flow_energy, 0.0);
  const ParsevalCheck ok = check_parseval(sp);
  EXPECT_TRUE(ok.ok) << ok.message;
  EXPECT_LT(ok.relative_difference, 1e-12);
  const ParsevalCheck bad = check_parseval(sp.total() * (1.0 + 1e-8), sp.field_energy);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.message.find("VIOLATED"), std::string::npos) << bad.message;
  EXPECT_FALSE(check_parseval(NAN, sp.field_energy).ok);
}

// A box that is not periodic: the Hann window's energy factor <w^2> = 1/4, and Parseval holds for
// the windowed field (a uniform flow: its windowed energy is 1/4 of its own).
TEST(Spectrum, WindowedBoxReportsTheWindowsEnergyFactor) {
  Scene s = periodic_box(2.0, 1.0);
  s.domain.sides[2].kind = s.domain.sides[3].kind = BoundaryKind::wall;
  FieldSolver uniform([](const Vec&) { return Vec(1.0, 0.0, 0.0); });
  const Spectrum sp = energy_spectrum(s, uniform, 32);
  EXPECT_TRUE(sp.windowed);
  EXPECT_NEAR(sp.window_energy_factor, 0.25, 1e-12);
  EXPECT_NEAR(sp.unwindowed_energy, 0.5, 1e-12);
  EXPECT_NEAR(sp.field_energy, 0.125, 1e-12);
  EXPECT_TRUE(check_parseval(sp).ok) << check_parseval(sp).message;
}

}  // namespace
}  // namespace parallax

namespace parallax {
namespace {

// Writes a spectrum.csv (or the file named) of shells k = 1..n with E(k) = f(k) into dir.
std::filesystem::path spectrum_run(const std::string& name, int n,
                                   const std::function<double(double)>& f,
                                   const std::string& file = "spectrum.csv") {
  const auto dir = std::filesystem::temp_directory_path() / "parallax-test-spectra" / name;
  std::filesystem::create_directories(dir);
  Spectrum s;
  s.shell_width = 1.0;
  for (int m = 1; m <= n; ++m) s.k.push_back(m), s.energy.push_back(f(m));
  s.field_energy = s.total();
  write_spectrum(dir / file, s, 1.0);
  return dir;
}

TEST(CompareSpectra, RoundOffShellsAreLeftOutAndTimedFilesRead) {
  // k = 1 holds round-off in both (a mode the flow's symmetry keeps empty: 1e-33 against 1e-32),
  // which is no energy to compare; the rest 10 % apart.
  auto f = [](double scale) {
    return [scale](double k) { return k == 1 ? 1e-33 * scale : scale * std::pow(k, -3.0); };
  };
  const double h = std::numbers::pi / 30.0;  // shells 1..10 compared
  const auto ref = spectrum_run("timed", 60, f(1.0), spectrum_file(9.0));
  const auto run = spectrum_run("timed-run", 30, f(1.1), spectrum_file(9.0));
  EXPECT_NEAR(compare_spectra("spectrum_error_t9", run, h, ref, h), std::log(1.1), 1e-9);
  EXPECT_TRUE(std::isnan(compare_spectra("spectrum_error", run, h, ref, h))) << "no spectrum.csv";
  // Energy where the reference has round-off only is compared, and fails.
  const auto filled = spectrum_run(
      "timed-filled", 30, [](double k) { return std::pow(k, -3.0); }, spectrum_file(9.0));
  EXPECT_GT(compare_spectra("spectrum_error_t9", filled, h, ref, h), 60.0);
}

TEST(CompareSpectra, ErrorOverTheResolvedThirdAndTheFactorTwoDeparture) {
  const auto ref = spectrum_run("ref", 200, [](double k) { return std::pow(k, -3.0); });
  // 20 % high everywhere, and 3 times high from k = 30 on.
  const auto run =
      spectrum_run("run", 100, [](double k) { return std::pow(k, -3.0) * (k < 30 ? 1.2 : 3.0); });
  // h = pi / 90: the cut-off is 90, its third 30: the shells 1..30 compared, k = 30 included.
  const double h = std::numbers::pi / 90.0;
  // spectrum.csv holds 10 significant digits.
  EXPECT_NEAR(compare_spectra("spectrum_error", run, h, ref, h / 2), std::log(3.0), 1e-9);
  EXPECT_NEAR(compare_spectra("spectrum_error", run, 3 * h, ref, h / 2), std::log(1.2), 1e-9);
  EXPECT_DOUBLE_EQ(compare_spectra("spectrum_departure_wavenumber", run, h, ref, h / 2), 30.0);
  // Never departing within its cut-off: the cut-off itself.
  const auto close = spectrum_run("close", 100, [](double k) { return 1.5 * std::pow(k, -3.0); });
  EXPECT_NEAR(compare_spectra("spectrum_departure_wavenumber", close, h, ref, h / 2), 90.0, 1e-9);
  // A missing file, an empty shell or an unknown metric: NaN, never a pass.
  EXPECT_TRUE(std::isnan(compare_spectra("spectrum_error", run, h, run / "none", h)));
  const auto hole = spectrum_run("hole", 100, [](double k) { return k == 7 ? 0.0 : 1.0; });
  EXPECT_TRUE(std::isnan(compare_spectra("spectrum_error", hole, h, ref, h / 2)));
  EXPECT_TRUE(std::isnan(compare_spectra("spectrum_slope", run, h, ref, h / 2)));
}

}  // namespace
}  // namespace parallax
