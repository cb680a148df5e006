#pragma once
// The velocity and length scales of a scene: what its Reynolds number, its energy guard and a
// weakly compressible solver's speed of sound are measured against.
#include "core/scene.h"

namespace parallax {

// Taylor–Green: U; a lid: its speed; an inflow: its peak; Gerstner: the orbital speed omega A at
// the surface; Poiseuille: the peak a H^2 / (8 nu); a tank or a column under gravity: sqrt(g H).
double velocity_scale(const Scene& scene);
// Taylor–Green: the wavelength; Gerstner: the wavelength; a body: its diameter; a tank or column:
// the fluid height; otherwise the box height.
double length_scale(const Scene& scene);
// The velocity and length of force coefficients: reference.velocity, or the mean of the inflow
// profile at its peak (2/3 of a parabola's peak per transverse axis), or velocity_scale; and
// reference.length, or the first body's diameter, or length_scale.
double coefficient_velocity(const Scene& scene);
double coefficient_length(const Scene& scene);
// The fluid's volume (area in 2D) at rest.
double fluid_volume(const Scene& scene);
// rho U^2 V / 2 plus, under gravity, rho g H V: the energy a healthy run stays well below.
double energy_scale(const Scene& scene);

}  // namespace parallax
