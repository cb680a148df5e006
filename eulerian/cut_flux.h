#pragma once
// Cut-cell fluxes for the projection of a scene with bodies (2D; scene option `cut_cells`). On
// the MAC grid a face whose segment a body's boundary crosses carries, as a staircase, either its
// full area times the velocity at its centre (centre in the fluid) or nothing (centre in the
// body). Here its flux is the integral over the open part of the face of the velocity
// reconstructed along the face:
//   centre in the fluid   the line through u_f (at the centre) and the same component's next
//                         fluid face away from the body, over the open part (extrapolated from
//                         the centre toward the wall);
//   centre in the body    the line through the wall (u = 0) and that next fluid face, over each
//                         open piece.
// Both are exact for a velocity linear along the face, so the net flux of a cut cell is one order
// better than the staircase's (test_cut_flux.cpp). The discrete divergence becomes B u / V_c, with
// B the cells' net-flux operator on the free faces (momentum and outflow faces outside the
// bodies), and the projection that makes B u = 0 is
//   u = u* + dt W^-1 B^T phi,    (B W^-1 B^T) phi = -B u* / dt   (symmetric positive definite),
// with the face masses W_k = sum over the faces g whose flux u_k carries of c_gk delta_g (delta_g
// the distance between the centres across g), so that G = -W^-1 B^T is the exact gradient of a
// linear pressure; away from the body W = V_f and the operator is the box's (poisson.h). The
// momentum equation's pressure term uses the same G, and the convection transports with the cut
// faces' flux velocities (transport_velocity), so that its mass fluxes balance as B u = 0 does.
// Solid faces are not unknowns of the projection: they stay at the body's velocity.
//
// Small cells: a cut cell whose open faces' flux coefficients sum to less than `merge` times its
// perimeter would have its pressure set by a sliver's flux alone (on the DFG cylinder such cells
// took pressures 600 times the stagnation pressure and moved the 2D-1 drag by 0.3 %); it is merged
// with a neighbour along its most open faces (on the same rank), the two sharing one flux balance
// and one pressure. Needs an outflow side.
#include <string>
#include <utility>
#include <vector>

#include "core/scene.h"
#include "eulerian/boundary.h"
#include "eulerian/layout.h"

namespace parallax::eulerian {

class CutFluxes {
 public:
  // Cut cells whose open perimeter fraction is below `merge` are merged (0: none).
  CutFluxes(const std::vector<Body>& bodies, const Layout& layout, const BoundaryConditions& bc,
            double merge);

  // div_c += (B u - V_c (D u)_c) / V_c on the owned cells: what the cut faces change in the
  // staircase divergence D u (u ghosted, div the cell DMDA's owned array).
  void add_divergence(const double* u_local, double* div) const;
  // B W^-1 B^T on the cell DMDA; an empty row (a cell inside a body, a merged cell) gets the
  // row of the identity.
  MatHandle poisson_matrix() const;
  // u += dt W^-1 B^T phi on the free faces (u and phi global vectors).
  void correct(PetscVec phi, double dt, PetscVec u) const;
  // out += scale G p on the momentum faces, G = -W^-1 B^T: the gradient the projection applies,
  // which the momentum equation's pressure term must equal (global vectors).
  void add_gradient(PetscVec p, double scale, PetscVec out) const;
  // w = (flux through the open part) / (face area) on the owned cut faces (w the face DMDA's
  // owned array, u ghosted); elsewhere w = u is the caller's. The transporting velocity whose
  // staircase divergence is B u / V_c.
  void transport_velocity(const double* u_local, double* w) const;
  // phi of each merged small cell = its partner's (phi a global cell vector).
  void share_merged(PetscVec phi) const;
  long merged_cells() const;  // over all ranks
  std::string describe() const;

 private:
  struct Term {
    long cell;      // owned cell (flat owned index)
    double volume;  // its volume
    long face;      // ghosted face entry
    double flux;    // coefficient of u[face] in the cell's net flux change
  };
  std::vector<Term> terms_;
  struct Flux {
    long face;                                   // owned entry
    std::vector<std::pair<long, double>> terms;  // ghosted entries, coefficient / area
  };
  std::vector<Flux> fluxes_;
  struct Merge {
    long cell, target;  // owned flat cell indices
    double volume, target_volume;
  };
  std::vector<Merge> merges_;
  MatHandle b_;                        // net flux of each owned cell over the free faces
  VecHandle inverse_volume_;           // 1 / W on free faces, 0 elsewhere (face DMDA global)
  VecHandle momentum_inverse_volume_;  // the same on the momentum faces only
  mutable VecHandle work_;
  double merge_ = 0.0;
};

}  // namespace parallax::eulerian
