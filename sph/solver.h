#pragma once
// Weakly compressible SPH (seed notes ch. 11; Monaghan 1994, 2005): the Euler / Navier–Stokes
// equations in their particle (semi-Lagrangian) form,
//   dx_a/dt = u_a,
//   drho_a/dt = sum_b m_b u_ab . grad_a W_ab + delta-SPH diffusion        (sph/continuity.h),
//   du_a/dt = -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab + viscous + g   (sph/momentum.h),
//   p = B [(rho/rho0)^7 - 1]                                              (sph/eos.h),
// with Adami et al. (2012) wall dummies (sph/walls.h, sph/wall_pressure.h), periodic images
// through the cell list (sph/cell_grid.h), the seed's two-stage Verlet or a kick-drift-kick
// integrator (sph/integrators.h), Lind et al. (2012) shifting (sph/shifting.h). Serial plus
// OpenMP: one MPI rank.
#include <chrono>
#include <memory>
#include <optional>

#include "core/force_series.h"
#include "core/solver.h"
#include "sph/body_forces.h"
#include "sph/dynamics.h"
#include "sph/integrators.h"
#include "sph/open_boundaries.h"
#include "sph/system.h"
#include "sph/wave_record.h"

namespace parallax::sph {

class SphSolver final : public Solver {
 public:
  std::string_view name() const override { return "sph"; }
  OptionSchema options() const override;
  Support supports(const Scene& scene) const override;
  std::vector<Term> terms(const Scene& scene) const override;
  std::vector<StabilityBound> bounds(const Scene& scene, const Resolution& level) const override;
  void start(const Scene& scene, const Resolution& level) override;
  double time() const override { return system_->time; }
  double stable_dt() const override;
  void advance(double dt) override;
  Diagnostics diagnostics() const override;
  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override;
  std::optional<double> surface_elevation(double x) const override;
  ResolutionInfo resolution() const override;
  Metrics metrics() const override;
  void write(Output& out) const override;
  void save(Checkpoint& checkpoint) const override;
  void load(const Checkpoint& checkpoint) override;

 private:
  const Scene* scene_ = nullptr;
  std::unique_ptr<System> system_;
  std::unique_ptr<Dynamics> dynamics_;
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<WaveRecord> wave_;
  std::unique_ptr<OpenBoundaries> open_;     // null without inflow or outflow sides
  std::unique_ptr<BodyForces> body_forces_;  // the first body of monitor.forces, or null
  std::vector<ForceRecord> force_series_;    // one record per step
  void measure_forces();
  // The enstrophy of a periodic box without bodies (monitored, as by the other solvers).
  std::optional<double> enstrophy() const;
  double advance_seconds_ = 0.0;
};

}  // namespace parallax::sph
