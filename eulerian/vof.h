#pragma once
// The liquid's volume fraction c on the cells, carried by the face velocities: geometric volume of
// fluid with a piecewise-linear interface in each cut cell (PLIC, plic.h).
//  - Reconstruction: the normal by Youngs' method (1982: minus the gradient of c averaged from the
//    cell's corners, a 3 x 3 (x 3) stencil with weights 1-2-1 across), the plane constant from c.
//  - Advection: the operator-split scheme of Weymouth & Yue (2010, J. Comput. Phys. 229:2853,
//    "Conservative volume-of-fluid method for free-surface simulations on Cartesian-grids"): each
//    sweep along an axis moves the geometric fluxes of the swept slabs and adds back
//      c_c (u_{i+1/2} - u_{i-1/2}) dt / w_i,  c_c = 1 where c > 1/2 at the start of the step, else
//      0,
//    the sweep's share of c div u. Summed over the sweeps these terms are c_c dt div u, zero for a
//    solenoidal velocity: the liquid's volume is conserved to the divergence's tolerance and the
//    round-off, and c stays in [0, 1] for sum_a |u_a| dt / w_a <= 1/2 (their §3). The sweeps'
//    order reverses with every step (xy, yx; xyz, zyx: Strang's symmetric splitting over two
//    steps, and a flow uniform along z sweeps in 3D as in 2D).
//    Why split rather than unsplit: the split sweeps are exactly conservative and bounded with a
//    one-dimensional flux per face, where the unsplit geometric schemes (Rider & Kothe 1998) need
//    the corner fluxes and a polygon clipping per face, in 3D a polyhedron's.
// c lives on a DMDA of the layout's cells with three ghost layers (the Youngs normal of a ghost
// cell is the upwind plane of a face on the rank's edge; a height function of an owned cell sums
// three cells up and down); a bounded axis mirrors c (no liquid crosses a wall, whose normal
// velocity is zero).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/checkpoint.h"
#include "core/vec.h"
#include "eulerian/layout.h"
#include "eulerian/plic.h"

namespace parallax::eulerian {

// The fraction of the box [lo, hi] where inside(x) < 0, by bisecting the box where the function
// changes sign at its corners or centre, `depth` times at most, the last boxes cut by the plane of
// the function's linear part (exact for a plane; for a curved interface the error falls as the
// curvature times the last boxes' width squared).
double sampled_fraction(const std::function<double(const Vec&)>& inside, const Vec& lo,
                        const Vec& hi, int dim, int depth = 8);

class VolumeOfFluid {
 public:
  explicit VolumeOfFluid(const Layout& layout);

  // c of each cell from fraction(lo, hi) of its box.
  void set(const std::function<double(const Vec& lo, const Vec& hi)>& fraction);
  // One step of dt by the face velocities: the layout's ghosted face array, boundary values set.
  void advect(const double* u_local, double dt);
  // The largest dt the scheme keeps bounded: 1/2 over max of sum_a |u_a| / w_a on the cells.
  double stable_dt(const double* u_local) const;

  PetscVec fraction() const { return c_; }
  // c on the ghosted box (three layers, mirrored across walls), current after every change.
  PetscVec fraction_local() const { return c_local_; }
  const IndexBox& ghost_box() const { return ghosted_; }
  DM dm() const { return dm_; }
  double liquid_volume() const;         // sum of c V over the domain
  std::array<double, 2> range() const;  // min and max of c
  // L1 distance to another fraction field of the same layout: sum |c - other| V.
  double distance(PetscVec other) const;
  std::string describe() const;

  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

 private:
  void refresh();                           // c_ -> c_local_, mirrored across the walls
  void reconstruct(const IndexBox& cells);  // planes_ of the cut cells in `cells`
  void sweep(int axis, const double* u_local, double dt);

  const Layout& layout_;
  DmHandle dm_;
  VecHandle c_, c_local_;
  IndexBox owned_, ghosted_;
  // Per ghosted cell: the normal in the cell's unit-cube coordinates and the plane constant; a zero
  // normal marks a full, empty or unreconstructible cell, whose flux is c times the swept volume.
  std::vector<std::array<double, 4>> planes_;
  std::vector<double> start_, next_;  // c at the step's start (for c_c), the sweep's result
  long steps_ = 0;
};

}  // namespace parallax::eulerian
