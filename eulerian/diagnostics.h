#pragma once
// What the solver measures on its staggered fields: kinetic energy, errors against an exact
// solution, the Gerstner window's mean current, and the velocity at arbitrary points.
#include <span>

#include "core/analytic/exact_flow.h"
#include "core/analytic/gerstner.h"
#include "core/solver.h"
#include "eulerian/layout.h"

namespace parallax::eulerian {

// rho / 2 sum_d sum_f V_f u_f^2 over every face of the domain (half volumes on the boundary).
double kinetic_energy(const Layout& layout, PetscVec u_local, double density);

// Where each velocity component of a MAC cell lives, in cells from its lower corner (Solver::
// staggering): component d on the faces normal to axis d.
std::array<Vec, 3> mac_staggering();
// The layout's cells per axis, their count and the smallest width (Solver::resolution).
ResolutionInfo grid_resolution(const Layout& layout);
// The enstrophy <|w|^2>/2 over a periodic box, w the discrete curl of the face velocities (MAC
// differences) on the cells' edges, in 2D w = dv/dx - du/dy at the corners; the ghosts must be
// filled. On a periodic MAC grid with D u = 0, 2 nu <|w|^2>/2 is the viscous operator's exact
// dissipation of the discrete energy (sum |curl u|^2 = sum |grad u|^2 by summation by parts).
double enstrophy(const Layout& layout, PetscVec u_local);

// Relative L2 error of the velocity on the staggered points the momentum equation advances,
// weighted by their control volumes: sqrt(sum V (u - u_exact)^2 / sum V u_exact^2).
double velocity_error_l2(const Layout& layout, PetscVec u_local, const ExactFlow& exact, double t);

// Relative L2 error of the kinematic pressure (mean removed on both) against p_exact / rho at t.
double pressure_error_l2(const Layout& layout, PetscVec p, const ExactFlow& exact, double density,
                         double t);

// The Eulerian mean current u(y) averaged over x on every row of u points, against the exact
// average (Gerstner::mean_current): max_y |u_h - u| / max_y |u|.
double mean_current_error(const Layout& layout, PetscVec u_local, const Gerstner& wave, double t);

// Bilinear (trilinear) interpolation of each staggered component; collective: each rank answers
// the points in its cells, then an all-reduce. Points outside the box get NaN.
void sample_velocity(const Layout& layout, PetscVec u_local, std::span<const Vec> points,
                     std::span<Vec> out);

}  // namespace parallax::eulerian
