#pragma once
// The eulerian solver: incompressible Navier–Stokes (seed notes eq. 3.11–3.12),
//   du/dt + div(u u) = -grad p / rho + nu lap u + g + a,   div u = 0,
// by finite volumes on a staggered (MAC) Cartesian grid, uniform or stretched per axis, laid out on
// PETSc DMDAs (layout.h), 2D or 3D, distributed with MPI.
//
// Space (second order): pressure in the cells, each velocity component on the faces normal to it
// (Harlow & Welch 1965); divergence and gradient exactly adjoint (projection.h); convection in the
// symmetry-preserving flux form of Verstappen & Veldman 2003 (advection.h), which conserves kinetic
// energy; the viscous Laplacian per component on its control volume (viscous.h); boundary
// conditions through face values and ghosts (boundary.h).
//
// Time (second order): incremental pressure correction (stepper.h) with Adams–Bashforth 2 for
// convection and Crank–Nicolson for viscosity, p^{n+1/2} = p^{n-1/2} + phi - (nu/2) D u*. Why this
// and not a low-storage Runge–Kutta with a pressure increment per stage: one Poisson solve per step
// instead of three, the cost that dominates a projection step, for the same second order in
// velocity (RK3/CN is second order too, limited by CN); the viscous term is implicit, so the step
// is bounded by advection alone, dt <= CFL / max(sum_a |u_a| / h_a). AB2's weak growth on the
// imaginary axis, |G| ~ 1 + (lambda dt)^4 / 4, is negligible at the Courant numbers used (0.5)
// and is held by the viscous damping up to CFL 1; above, it is not (at CFL 1.5 the DFG 2D-2
// cylinder sheds at 2.3 times its Strouhal number without blowing up): a scene asking for more
// than CFL 1 is refused.
//
// Pressure: M phi = -V D u* / dt, M = -V D G, solved to an absolute tolerance that bounds the RMS
// divergence after projection, h |D u| / U, by `divergence_tolerance` (default 1e-12): CG with
// geometric multigrid on the DMDA hierarchy (default, multigrid.h) or hypre BoomerAMG, set up once,
// previous increment as the initial guess, constant null space where no boundary fixes p; FFTW for
// boxes periodic in every direction (poisson.h).
//
// Bodies (fixed circles): a sharp immersed boundary, no-slip where the wall crosses the grid lines
// (immersed.h), on a grid graded toward the body; forces by a momentum balance and by the surface
// integral, the DFG probes (forces.h). The projection sees the body as a staircase of solid faces,
// or, with the option `cut_cells`, through fluxes integrated over the open part of each cut face
// (cut_flux.h). On DFG 2D-1 (D/16, D/32, D/64) the cut cells give drag errors 0.070, 0.032,
// 0.012 % (staircase 0.055, 0.027, 0.039 %), pressure differences -2.0, -0.47, -0.10 % (-2.4,
// -0.78, -0.21 %) and the two force measurements 4.7, 1.3, 0.23 % apart (6.5, 3.2, 0.59 %), so the
// 2D-1 scene uses them; on 2D-2 at D/32 they give Cd_max 3.2406, just above its band [3.22, 3.24],
// and Cl_max 0.977 (staircase 3.2338, 0.972), so the shedding scenes keep the staircase. There
// the maximum lift stays below its band on every grid tried at D/32 (0.949-0.978; a uniform grid
// with cut cells 0.978) and moves by less than 0.1 % with the time step, the force box, or the
// grid upstream and in the far wake; with cut cells it is 0.977, 0.981, 0.983 at D/32, D/48,
// D/64, converging at order 1.3 towards about 0.987, just below the band. The shortfall is made
// near the body: D/64 only in [0.12, 0.30] x [0.12, 0.28] and D/32 elsewhere gives 0.982; the
// outflow (a channel twice as long: +0.07 % at D/16) and the averaging window (the lift peaks are
// constant to 1e-5 from t = 8 to 12) are not it. The lift swings from -0.990 to 0.952, -1.013 to
// 0.977 and -1.017 to 0.982 (D/16, D/32, D/64 near the body): half the swing 0.971, 0.995, 1.000
// about a midpoint of -0.019, -0.018, -0.018 (time means -0.017, -0.016, -0.015; the cylinder sits
// 0.005 below the channel's axis, and on the axis the lift stays at 1e-9, test_bodies.cpp). The
// swing moves little from D/32 to D/64; the offset, which keeps the maximum below 0.99, neither;
// the staircase gives the same (-0.019 and -0.018 at D/16 and D/32, half swings 0.976, 0.990). The
// Shortley–Weller wall stencil in place of Gibou's symmetric one lowers the maximum lift (0.910
// against 0.952 at D/16) and raises the 2D-1 drag error (0.12 % against 0.07 %). OpenFOAM
// (pimpleFoam, backward, body-fitted O-grid, dt = 0.00025; eulerian/bench/openfoam_dfg2d2.py)
// puts the midpoint at the same place, -0.017 on 26k, 41k, 59k and 80k cells: the offset is not
// particular to this scheme. Its swing does not settle on those meshes: Cl_max 0.963, 0.984,
// 0.995, 1.002 (the last three from the approach to the limit cycle after starting from a coarser
// case's fields, --map-from), rising at order 1.5-2 in the cell size, at a step fixed while the
// Courant number grows; much of that rise is the step's: on 59k cells dt = 0.000125 lowers Cl_max
// from 0.995 to about 0.979 (minimum -1.028 to -1.014), where this solver's maximum moves by less
// than 0.1 % with its step. So OpenFOAM cannot say where the maximum converges.
// This solver's two sequences extrapolate to about 0.987 (staircase 0.9570, 0.9719, 0.9795 at
// D/16, D/32, D/64: order 0.97; cut cells: above), so which side of 0.99 the maximum lies on is
// not settled by either code.
//
// References: Harlow & Welch 1965, Phys. Fluids 8:2182; Kim & Moin 1985, J. Comput. Phys. 59:308;
// Brown, Cortez & Minion 2001, J. Comput. Phys. 168:464; Verstappen & Veldman 2003, J. Comput.
// Phys. 187:343; Guermond, Minev & Shen 2006, Comput. Methods Appl. Mech. Engrg. 195:6011.
#include <memory>

#include "core/solver.h"

namespace parallax::eulerian {

std::unique_ptr<Solver> make_solver();

}  // namespace parallax::eulerian
