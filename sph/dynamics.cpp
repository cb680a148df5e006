#include "sph/dynamics.h"

#include <omp.h>

namespace parallax::sph {

Dynamics::Dynamics(const Scene& scene, const Settings& settings, const OpenBoundaries* open)
    : interactions_(make_interactions(settings)), exact_(scene), open_(open) {
  if (settings.shifting) shifting_ = std::make_unique<Shifting>(settings.shifting_coefficient);
  fused_sums_ = shifting_ && settings.integrator == IntegratorKind::verlet;
}

void Dynamics::walls(System& s) const {
  s.equation_of_state();
  if (open_) {
    const double t0 = omp_get_wtime();
    open_->prescribe(s, *interactions_);
    s.profile.buffers += omp_get_wtime() - t0;
  }
  interactions_->wall_pressure(s);
  exact_.update(s.walls, s.eos, s.dim(), s.time);
}

void Dynamics::momentum(System& s) const {
  const double t0 = omp_get_wtime();
  walls(s);
  s.profile.pairs += interactions_->momentum(s);
  s.profile.targets += static_cast<double>(s.fluid.size());
  if (open_) open_->clear_forces(s);
  if (s.fluid.measure_body) {
    // Minus the fluid's momentum change due to the body's particles: the force on the body.
    const FluidParticles& f = s.fluid;
    const long n = f.size();
    double fx = 0.0, fy = 0.0, fz = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : fx, fy, fz) if (n >= parallel_from)
    for (long i = 0; i < n; ++i) {
      fx -= f.mass[i] * f.body_force[0][i];
      fy -= f.mass[i] * f.body_force[1][i];
      fz -= f.mass[i] * f.body_force[2][i];
    }
    s.body_force = Vec(fx, fy, fz);
    s.body_force_time = s.time;
  }
  s.profile.sweeps += s.has_walls() ? 2 : 1;
  s.profile.interactions += omp_get_wtime() - t0;
}

void Dynamics::continuity(System& s) const {
  const double t0 = omp_get_wtime();
  exact_.update(s.walls, s.eos, s.dim(), s.time);
  s.hydrostatic_density();
  interactions_->continuity(s, fused_sums_);
  if (open_) open_->clear_density_rates(s);
  ++s.profile.sweeps;
  s.profile.interactions += omp_get_wtime() - t0;
}

void Dynamics::regularise(System& s, double dt) const {
  if (shifting_) shifting_->apply(s, *interactions_, dt, fused_sums_);
}

}  // namespace parallax::sph
