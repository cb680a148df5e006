#pragma once
// The spectral reference: incompressible Navier–Stokes on a periodic box by the pseudo-spectral
// (Fourier–Galerkin with collocation products) method, the reference turbulence studies trust.
//
//   d u^/dt = P[ F(u x w) ]_(2/3) - nu |k|^2 u^ + f^,    P = I - k k^T / |k|^2,
//
// the nonlinear term in rotational form (its gradient part, with the pressure, is what the
// Leray projector P removes), products taken on the collocation points and dealiased by the
// 2/3 rule (every mode with |k_a| > N_a / 3 along some axis is zeroed, Orszag 1971). The viscous
// term is integrated exactly by the integrating factor exp(-nu |k|^2 t), the rest by the classical
// fourth-order Runge–Kutta scheme in the factor's variables (Lawson's IF-RK4). The step follows
// the advective CFL, dt = cfl / max sum_a |u_a| / h_a; viscosity sets no bound.
//
// Fields are FFTW real-to-complex transforms with u^ = FFT(u) / N, on collocation points at the
// cell centres of an N_x x N_y (x N_z) grid of the box (`cells` of a level), in 2D or 3D: the
// same loops with one more index; the vorticity is its z component in 2D and a vector in 3D.
//
// sample_velocity evaluates the Fourier series at the points themselves (spectral interpolation,
// exact for the discrete solution); in 2D points that share a y share the inner sums, in 3D each
// point sums every kept mode.
#include <memory>

#include "core/solver.h"

namespace parallax {

std::unique_ptr<Solver> make_spectral_solver();

namespace spectral {

// A steady body force of one Fourier mode, f = amplitude sin(2 pi mode y / Ly) e_x (Kolmogorov
// forcing); the steady state of the forced Stokes balance is u = f / (nu k^2). Built only when a
// caller sets it (the scenes have no such term; the solver's tests do).
struct Forcing {
  double amplitude = 0.0;  // m/s^2
  int mode = 1;
};

// Sets the forcing of a spectral solver made by make_spectral_solver (before start()).
void set_forcing(Solver& solver, const Forcing& f);

}  // namespace spectral

}  // namespace parallax
