#pragma once
// Metrics computed from a whole run rather than by a solver: the time series of monitor.csv against
// exact solutions and published data, and velocities sampled through Solver::sample_velocity. The
// names the bench compares across solvers (velocity_error_l2, kinetic_energy_decay_error,
// phase_speed_error, surface_elevation_error) are computed here only, by one formula on the same
// points and times for every solver; a solver's own estimator of such a quantity is named
// *_native. A metric that cannot be computed is NaN, never 0.
#include "core/monitor.h"
#include "core/scene.h"
#include "core/solver.h"

namespace parallax {

Metrics run_metrics(const Scene& scene, const Solver& solver, const MonitorLog& log);

// Pieces, exposed for tests.
double ghia_max_deviation(const Scene& scene, const Solver& solver);
// The lid-driven cavity at Re = 1000 against Botella & Peyret's (1998) Chebyshev solution: the
// extrema of u on x = 1/2 and of v on y = 1/2 (centreline_u_min, centreline_v_max,
// centreline_v_min, in lid speeds) and the largest deviation of the three (botella_max_deviation).
Metrics botella_peyret_extrema(const Scene& scene, const Solver& solver);
// The common sample points: the cell centres of an n x n grid of the box that lie in the exact
// flow's fluid at time t, and still do one sample spacing higher (so that a solver whose free
// surface differs from the exact one by less than that has fluid there too).
std::vector<Vec> fluid_samples(const Scene& scene, int n, double t);
// Relative L2 error of the solver's velocity on fluid_samples(n) at the solver's time.
double velocity_error_l2_sampled(const Scene& scene, const Solver& solver, int samples_per_axis);
// Mean period of the upward zero crossings of x(t) - mean(x); NaN with fewer than two crossings.
double crossing_period(const std::vector<double>& t, const std::vector<double>& x);
// surface_elevation_error and phase_speed_error from the monitored gauges (NaN when a gauge is
// missing, holds NaN or crosses its mean fewer than twice).
void gerstner_gauges(const Scene& scene, const MonitorLog& log, Metrics& m);
// Gerstner's wave's own 2D instability at the scene's steepness, from the linear stability
// analysis tabulated in validation/reference/gerstner_linear_stability_2d.csv:
// linear_instability_rate (1/s) and linear_instability_efolds (that rate times the time the run
// reached: how far a perturbation the scheme seeded has grown). Only where the table holds: the
// steepness one of its rows, one wavelength in the box (perturbations periodic with the wave), and
// for the depth-dependent rows a depth of one wavelength over the bottom label line on the exact
// orbits; nothing otherwise (no interpolation between rows of different modes).
void gerstner_linear_instability(const Scene& scene, double time, Metrics& m);
// The doubly periodic shear layer's vortices: the connected regions (8 neighbours, across the
// periodic sides) where the Okubo–Weiss parameter W = s_n^2 + s_s^2 - w^2 (strain squared minus
// vorticity squared) is below -fraction of its most negative value: rotation-dominated cores,
// which the braids (strain-dominated) separate. The velocity is sampled on an n x n grid of cell
// centres and differenced by centred differences. Two in the resolved flow at t = 1 (one vortex
// per layer); more are the spurious vortices of an under-resolved scheme. Empty when the sampled
// velocity is not finite.
struct Vortex {
  Vec x;       // the point of its largest |w|
  double w;    // that vorticity
  long cells;  // the region's size in sample cells
};
std::vector<Vortex> vortices(const Scene& scene, const Solver& solver, int n, double fraction);
// front_position_error_max against the scene's dam-break data up to T = 2.5 (NaN when the record
// does not reach a reference time).
void dam_break_front(const Scene& scene, const MonitorLog& log, Metrics& m);

}  // namespace parallax
