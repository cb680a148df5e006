#pragma once
// The label solver's vorticity scheme (`solvers: lagrangian: scheme: spectral`): the labels of a
// free-surface wave on a Fourier x Chebyshev grid (spectral_grid.h), stepped by CauchyStep
// (cauchy_step.h), which holds J and the Cauchy invariant of every cell to the Newton tolerance.
// Inviscid waves with the bottom label line prescribed (gerstner-deep*); one MPI rank (the
// spectral operators are global; scheme q2 is the one that distributes). The pressure is
// recovered from the momentum equation across the rows (7.7, b component), integrated down from
// p = p_atm on the surface.
#include <complex>
#include <memory>

#include "core/solver.h"
#include "lagrangian/cauchy_step.h"
#include "lagrangian/label_flow.h"
#include "lagrangian/phase_fit.h"

namespace parallax::lagrangian {

// What the scheme measures every step (monitor.csv columns, end-of-run metrics).
struct SpectralSnapshot {
  double kinetic = 0, potential = 0, position_error = 0, velocity_error = 0;
  // The energy of the last step at its midpoint: |(X1 - X0)/dt|^2 / 2 and g (Y0 + Y1)/2 (NaN
  // before the first step), the quantity the time-symmetric step keeps bounded.
  double step_energy = NAN;
  double jacobian_error = 0, jacobian_pointwise = 0, cauchy_error = 0, cauchy_drift = 0;
  double weber_error = 0, distortion = 0, nyquist = 0;
  std::complex<double> surface_mode;
};

// The grid-scale power (the highest Fourier mode's share of the node velocities' power) up to
// which the label map counts as resolved: the default of the option grid_scale_limit.
inline constexpr double kResolvedGridScalePower = 1e-8;

class SpectralLabelSolver : public Solver {
 public:
  explicit SpectralLabelSolver(OptionSchema schema) : schema_(std::move(schema)) {}
  std::string_view name() const override { return "lagrangian"; }
  OptionSchema options() const override { return schema_; }
  Support supports(const Scene& scene) const override;
  std::vector<Term> terms(const Scene& scene) const override;
  std::vector<StabilityBound> bounds(const Scene& scene, const Resolution& level) const override;

  void start(const Scene& scene, const Resolution& level) override;
  double time() const override { return state_.t; }
  double stable_dt() const override { return static_dt_; }
  void advance(double dt) override;
  Diagnostics diagnostics() const override;
  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override;
  std::optional<double> surface_elevation(double x) const override;
  ResolutionInfo resolution() const override;
  Metrics metrics() const override;
  void write(Output& out) const override;
  void save(Checkpoint& c) const override;
  void load(const Checkpoint& c) override;

 private:
  std::vector<Term> built_terms() const;
  SpectralSnapshot measure() const;
  void observe(bool initial);
  Field pressure() const;
  Field pressure(const Field& x, const Field& y, const Field& ax, const Field& ay) const;
  // The work rate of the prescribed bottom line on the fluid at the last step's start.
  double bottom_power() const;
  // max |J - J0(b)| over the nodes, J from the node derivatives (as written to the fields).
  double node_jacobian_error() const;
  // The label (a, b) of the point x, if it lies in the fluid.
  std::optional<std::array<double, 2>> locate(const Vec& x) const;

  OptionSchema schema_;
  const Scene* scene_ = nullptr;
  std::unique_ptr<LabelFlow> flow_;
  std::unique_ptr<SpectralGrid> grid_;
  std::unique_ptr<CauchyStep> step_;
  SpectralState state_;
  Field ax_older_, ay_older_;  // the acceleration one step before state_.ax (pressure)
  double dt_older_ = 0.0;      // the step before the last
  double rho_ = 1000.0, g_ = 9.81, static_dt_ = INFINITY, distortion_limit_ = 50.0;
  double grid_scale_limit_ = kResolvedGridScalePower;
  double distortion_time_ = NAN;
  long steps_ = 0;
  SpectralSnapshot last_;
  // Run maxima and references.
  double e0_ = 0, ek0_ = 0, drift_max_ = 0, jacobian_max_ = 0, pointwise_max_ = 0;
  double cauchy_max_ = 0, cauchy_drift_max_ = 0, weber_max_ = 0, distortion_max_ = 0;
  double nyquist_max_ = 0, reference_dt_ = 0, bottom_work_ = 0;
  PhaseFit phase_;  // of the surface mode
};

}  // namespace parallax::lagrangian
