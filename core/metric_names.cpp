#include "core/metric_names.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parallax {

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = {
      // DESIGN.md core set
      "velocity_error_l2", "kinetic_energy_decay_error", "ghia_max_deviation", "drag_coefficient",
      "lift_coefficient", "pressure_difference", "recirculation_length", "drag_coefficient_max",
      "lift_coefficient_max", "strouhal_number", "phase_speed_error", "position_error_max",
      "surface_elevation_error", "energy_drift", "jacobian_error_max", "cauchy_invariant_error_max",
      "divergence_max", "front_position_error_max", "max_velocity", "pressure_profile_error",
      "interactions_per_second", "cell_steps_per_second",
      // solver-specific diagnostics reported beside them
      "pressure_error_l2_native", "kinetic_energy", "kinetic_energy_decay_rate",
      "poisson_iterations_mean", "poisson_iterations_max", "mean_current_error",
      "orbit_radius_error", "wave_decay_rate", "hourglass_energy_max", "distortion_time",
      "distortion_max", "particles_lost", "particle_steps_per_second", "label_steps_per_second",
      "weber_invariant_error_max", "isobar_deviation_max", "volume_drift", "density_error_max",
      "wave_amplitude_ratio",
      // lagrangian: the pointwise J error, the drift of the discrete Cauchy and Kelvin invariants
      "jacobian_pointwise_error_max", "cauchy_invariant_drift_max", "circulation_drift_max",
      "shake_iterations_mean", "node_alternation_energy_max",
      // lagrangian, scheme spectral: grid-scale content, the bottom line's work, the Newton solve
      "nyquist_energy_max", "bottom_work", "newton_iterations_mean", "jacobian_factorizations",
      // lagrangian, scheme spectral: J where it is imposed (a residual) and at the nodes (an error)
      "jacobian_constraint_residual_max", "jacobian_node_error",
      // sph: where the time goes (s) and the mean neighbour count inside the kernel support
      "neighbour_search_seconds", "interaction_seconds", "integration_seconds",
      "neighbours_per_particle",
      // sph: of particles_lost, those that splashed out over the top of a wall, and the rest
      "particles_splashed_out", "particles_leaked",
      // eulerian bodies: the surface-integral forces beside the momentum balance's, their
      // relative difference, and how steady the drag is over the last tenth of the run
      "drag_coefficient_surface", "lift_coefficient_surface", "force_balance_difference",
      "drag_coefficient_change", "drag_coefficient_surface_max", "lift_coefficient_surface_max",
      // eulerian bodies: the low ends of the drag and lift swings of a shedding wake
      "drag_coefficient_min", "lift_coefficient_min",
      // bodies in a steady scene: the drag's standard deviation over the last quarter of the run
      // over its mean (core/force_series.h)
      "drag_coefficient_noise",
      // sph open boundaries: particles in and out, the fluid's count and its exact balance, how
      // well the particle volumes fill the fluid's space, and the seconds spent on buffers and
      // on the bodies' forces (sph/open_boundaries.h, sph/body_forces.h)
      "particles_inflow", "particles_outflow", "particles_backflow", "fluid_particles",
      "particle_count_imbalance", "fluid_volume_ratio", "buffer_seconds", "force_seconds",
      // a solver's own estimator of a shared quantity (the shared one is computed in
      // validation/run_metrics.cpp): the Eulerian face-volume and the label solver's mass-weighted
      // L2 velocity error, the label solver's Fourier-mode fit of the surface's phase speed, and
      // the energy decay of the solver's own kinetic energy (monitor.csv)
      "velocity_error_l2_native", "phase_speed_error_native", "kinetic_energy_decay_error_native",
      "kinetic_energy_decay_rate_native",
      // cross checks: two solvers' velocity sampled on one grid, the largest relative L2
      // difference over the output times they share
      "velocity_difference_l2", "wake_velocity_difference_l2",
      // the cavity at Re 1000: centre-line extrema and their largest deviation from Botella &
      // Peyret (1998)
      "centreline_u_min", "centreline_v_max", "centreline_v_min", "botella_max_deviation",
      // turbulence: the box means <w^2>/2 and <|grad w|^2>/2, the spectral solver's cost per
      // mode-step, and two runs' spectra compared shell by shell (validation/spectrum.h)
      "enstrophy", "palinstrophy", "mode_steps_per_second", "spectrum_error",
      "spectrum_departure_wavenumber",
      // decaying turbulence: the share of the energy lost that viscosity does not account for
      "numerical_dissipation_fraction",
      // the 3D Taylor–Green vortex at Re = 1600 against the DNS (validation/dissipation.h)
      "dissipation_peak", "dissipation_peak_time", "dissipation_peak_error",
      "dissipation_peak_time_error", "dissipation_error_max", "energy_error_max",
      "enstrophy_error_laminar", "kinetic_energy_at_t5", "numerical_dissipation_at_peak",
      // the Eulerian volume of fluid: the liquid's volume change (relative), how far c left [0, 1],
      // and a standing wave's amplitude against Prosperetti's (core/analytic/standing_wave.h)
      "liquid_volume_error", "volume_fraction_overshoot", "amplitude_error_max",
      // a drop at rest: the pressure jump against Laplace's and the spurious currents u mu / sigma
      "laplace_pressure_error", "capillary_number_max",
      // the doubly periodic shear layer: its vortices, spurious ones included
      "vortex_count",
      // the run loop: the largest step over the solver's stable step (above 1 only beyond bounds)
      "step_over_bound_max"};
  return names;
}

std::pair<std::string, double> split_spectrum_time(const std::string& name) {
  for (const char* base : {"spectrum_error", "spectrum_departure_wavenumber"}) {
    const std::string prefix = std::string(base) + "_t";
    if (!name.starts_with(prefix) || name.size() == prefix.size()) continue;
    const std::string time = name.substr(prefix.size());
    std::size_t used = 0;
    double t = NAN;
    try {
      t = std::stod(time, &used);
    } catch (const std::exception&) {
      continue;
    }
    if (used == time.size() && t > 0.0 && std::isfinite(t)) return {base, t};
  }
  return {name, NAN};
}

bool is_metric_name(const std::string& name) {
  const auto& names = metric_names();
  const std::string base = split_spectrum_time(name).first;
  return std::find(names.begin(), names.end(), base) != names.end();
}

}  // namespace parallax
