#pragma once
// The discrete divergence and gradient of the MAC grid, exactly adjoint:
//   (D u)_c = sum_a [u_a(c + e_a) - u_a(c)] / w_a(c)              on cells,
//   (G p)_f = [p(f) - p(f - e_a)] / delta_a(f)                     on faces of component a,
// with w the cell widths and delta the distances between neighbouring centres, so that
// sum_c V_c (D u)_c p_c = -sum_f V_f u_f (G p)_f over the faces where u is free (V the control
// volumes). The pressure Poisson matrix is M = -V D G (poisson_matrix.h); the projection
// u = u* - dt G phi with M phi = -V D u* / dt leaves D u = (residual of the solve) / V, which the
// tolerance of the solve bounds. On an outflow face phi = 0: G phi = -(+-) phi_c / (w_c / 2).
#include "eulerian/boundary.h"
#include "eulerian/layout.h"

namespace parallax::eulerian {

// D u on this rank's cells: `div` is the cell DMDA's owned array.
void divergence(const Layout& layout, const double* u_local, double* div);

// out += scale * beta * G p on the momentum faces (the faces the momentum equation advances);
// beta, when given, a coefficient per face in the layout's ghosted face array (1 / rho of a
// two-phase flow), else 1.
void add_gradient(const Layout& layout, const double* p_local, double scale, double* out,
                  const double* beta = nullptr);

// u_out = u_local on this rank's faces (u_out the face DMDA's owned array).
void copy_owned_faces(const Layout& layout, const double* u_local, double* u_out);

// u_out = u_local - dt beta G phi on the free faces (momentum and outflow faces); every other
// entry of u_out copies u_local (given boundary faces, ghosts beyond the walls). beta as above.
void correct_velocity(const Layout& layout, const BoundaryConditions& bc, const double* u_local,
                      const double* phi_local, double dt, double* u_out,
                      const double* beta = nullptr);

}  // namespace parallax::eulerian
