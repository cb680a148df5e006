#pragma once
// Kinetic-energy spectra on a common grid, whatever the solver stores inside: the velocity is
// sampled through Solver::sample_velocity on an n x n (x n in 3D) grid of cell centres of the box,
// Fourier transformed (FFTW, real to complex) with u^ = FFT / n^dim, and binned in shells of the
// physical wavenumber |k| = sqrt((2 pi i / Lx)^2 + (2 pi j / Ly)^2 (+ (2 pi l / Lz)^2)). The shells
// have the width of the smallest fundamental wavenumber, dk = 2 pi / (the longest side), the finest
// width at which every shell of a box holds a mode: E(k_m) = 1/2 sum over (m - 1/2) dk <= |k| <
// (m + 1/2) dk of |u^|^2, k_m = m dk. The shell m = 0 is the mean flow. Then E(0) + sum_m E(k_m) =
// <|u|^2> / 2 (Parseval), which energy_spectrum checks against the sampled field to 1e-10 relative.
//
// On a periodic box whose sample grid is the solver's own uniform grid, each component is sampled
// where the solver stores it (Solver::staggering: the MAC faces of the Eulerian solver), so that
// no interpolation filters the spectrum; a shift of the sample points changes only phases.
//
// A box that is not periodic in every direction is tapered with a Hann window w first. E is then
// the spectrum of the windowed field w u, and Parseval holds for its energy <|w u|^2> / 2; the
// window's energy factor <w^2> (1/4 in 2D, 1/8 in 3D) is reported beside it, not divided out.
// Points where a solver has no fluid count as zero velocity.
#include <filesystem>
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/solver.h"

namespace parallax {

struct Spectrum {
  std::vector<double> k;              // shell wavenumbers m dk (rad/m), m = 1, 2, ...
  std::vector<double> energy;         // E(k_m) per shell (m^2/s^2)
  double shell_width = 0.0;           // dk = 2 pi / max(Lx, Ly) (rad/m)
  double mean_flow_energy = 0.0;      // E(0) = |<w u>|^2 / 2, the shell m = 0
  double field_energy = 0.0;          // <|w u|^2> / 2 on the grid (w = 1 on a periodic box)
  double unwindowed_energy = 0.0;     // <|u|^2> / 2 on the grid
  double window_energy_factor = 1.0;  // <w^2>
  bool windowed = false;
  // E(0) + sum_m E(k_m): equals field_energy by Parseval.
  double total() const;
};

struct ParsevalCheck {
  bool ok = false;
  double relative_difference = 0.0;  // |spectrum - field| / field
  std::string message;               // one line for the spectrum.csv header and the terminal
};

// Whether a spectrum's total energy equals the sampled field's to `tolerance` relative.
ParsevalCheck check_parseval(double spectrum_energy, double field_energy, double tolerance = 1e-10);
ParsevalCheck check_parseval(const Spectrum& s, double tolerance = 1e-10);

Spectrum energy_spectrum(const Scene& scene, const Solver& solver, int n);
// The sample grid of a run's final spectrum: the solver's own square grid when it has one on a
// periodic box (Solver::staggering), else the scene's monitor.spectrum (0: no spectrum).
int spectrum_grid(const Scene& scene, const Solver& solver);
// The file of the spectrum taken at t (monitor.spectrum_times): spectrum_t<t>.csv, t as %g.
std::string spectrum_file(double t);
// Writes the spectrum with a header that states the shells, the window and the Parseval check;
// returns the check (the caller warns when it failed).
ParsevalCheck write_spectrum(const std::filesystem::path& csv, const Spectrum& s, double time);

// Two runs' final spectra (their spectrum.csv; with a metric suffix _t<T>, their spectra at t = T,
// spectrum_t<T>.csv) compared shell by shell, with h the runs' spacings:
//   spectrum_error: the largest |log(E / E_ref)| over the shells with k up to a third of the
//     smaller of the two cut-offs pi / h (the coarser run's well-resolved range);
//   spectrum_departure_wavenumber: the first shell k at which E leaves E_ref by a factor 2 either
//     way, looking up to the run's cut-off pi / h_run (the cut-off itself when it never does).
// Shells below 1e-12 of the reference's fullest in both runs (round-off: modes the flow's
// symmetry keeps empty) are left out. NaN when a file is missing, the shells differ, a compared
// shell holds no energy or the metric is neither of the two.
double compare_spectra(const std::string& metric, const std::filesystem::path& run, double h_run,
                       const std::filesystem::path& reference, double h_reference);

}  // namespace parallax
