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
// than CFL 1 is refused. The von Neumann analysis of the pair, its strict limit and the one a run
// of finite length shows, is eulerian/von_neumann.h; both are among the solver's bounds, and
// `parallax sweep` maps the measured edge (issue 24's note: on Taylor–Green within 9-19 %).
//
// Pressure: M phi = -V D u* / dt, M = -V D G, solved until the largest divergence after
// projection, max h |D u| / U, is below the option `divergence_tolerance` (settings.cpp): CG with
// geometric multigrid on the DMDA hierarchy (multigrid.h) or hypre BoomerAMG (the one for the
// assembled operator of cut cells; `pressure_solver: auto` picks it there), set up once,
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
// and Cl_max 0.977 (staircase 3.2338, 0.972), so the shedding scenes keep the staircase.
// On 2D-2 the staircase converges to the high-precision values of FEATFLOW (Q2/P1 finite
// elements, level 6, dt = 1/1600; validation/reference/cylinder_dfg_benchmark.csv): at D/16,
// D/32, D/64 Cd_max is +0.83, +0.20, 0.002 % off 3.22739, St -0.36, -0.16, -0.03 % off 0.30184,
// Cl_max -3.0, -1.49, -0.72 % off 0.98658 and Cl_min 2.5, 1.3, 0.68 % short of -1.02129, the lift
// at first order; Richardson's extrapolation of the three levels lands within 0.15 % of each
// (Cd_max 3.2246, Cl_max 0.9877, Cl_min -1.0218, St 0.3023). The lift swings about a midpoint of
// -0.0193, -0.0180, -0.0174 (FEATFLOW -0.0174; the cylinder sits 0.005 below the channel's axis,
// and on the axis the lift stays at 1e-9, test_bodies.cpp) with half-swings 0.9763, 0.9899, 0.9970
// (FEATFLOW 1.0039), so the converged maximum, about 0.987, lies below the 1996 band [0.99, 1.01]
// that the 2D-2 scene's lift check asks for. The lift's error is made near the body: D/64 only in
// [0.12, 0.30] x [0.12, 0.28] and D/32 elsewhere gives 0.982 (cut cells); the time step, the force
// box, the grid upstream and in the far wake, a channel twice as long (+0.07 % at D/16) and the
// averaging window each move it by less than 0.1 %. The Shortley–Weller wall stencil in place of
// Gibou's symmetric one lowers it (0.910 against 0.952 at D/16) and raises the 2D-1 drag error
// (0.12 % against 0.07 %). OpenFOAM (pimpleFoam, backward, PISO, body-fitted O-grid;
// eulerian/bench/openfoam_dfg2d2.py) puts the midpoint at -0.017 on 26k to 80k cells too, but its
// maximum moves with its step (59k cells: 0.995 at dt = 0.00025, about 0.979 at 0.000125): its
// 0.993 at dt = 0.00025 on 22.5k cells, inside the band, is not converged.
//
// Two phases (a scene with `fluid.above` or a `free_surface` side): eulerian/factory.cpp hands the
// scene to the free-surface solver (free_surface_solver.h, two_phase.h), the liquid's volume
// fraction by geometric VOF (vof.h) and the variable-density projection; this file's solver is the
// single-phase one.
//
// References: Harlow & Welch 1965, Phys. Fluids 8:2182; Kim & Moin 1985, J. Comput. Phys. 59:308;
// Brown, Cortez & Minion 2001, J. Comput. Phys. 168:464; Verstappen & Veldman 2003, J. Comput.
// Phys. 187:343; Guermond, Minev & Shen 2006, Comput. Methods Appl. Mech. Engrg. 195:6011.
#include <memory>

#include "core/solver.h"

namespace parallax::eulerian {

// The single-phase solver (factory.cpp dispatches between it and the free-surface one).
std::unique_ptr<Solver> make_solver();

}  // namespace parallax::eulerian
