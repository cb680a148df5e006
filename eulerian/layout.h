#pragma once
// The MAC (marker-and-cell, Harlow & Welch 1965) layout on PETSc DMDAs.
//
// Cell-centred scalars (pressure, its increment, divergence) live on a DMDA of the n_x x n_y (x
// n_z) cells. The face velocities live on a second DMDA with dof = dim: entry d of index (i, j, k)
// is the velocity component d on the lower face of cell (i, j, k) along axis d, so u(i, j) sits at
// (x_i, y_{j+1/2}) and v(i, j) at (x_{i+1/2}, y_j) with x_i the faces and x_{i+1/2} the centres.
// Along a wall-bounded axis there are n + 1 faces, so the velocity DMDA has n + 1 entries there;
// the extra entry of the other components (index n) is the ghost beyond the upper boundary. Along a
// periodic axis both DMDAs have n entries and face n is face 0. Both DMDAs share the ownership of
// the cells (the last rank of a bounded axis also owns face n), so a rank holds the faces of its
// cells. Nothing here is specific to 2D: the third axis of a 2D grid is one cell of unit depth.
#include <array>
#include <vector>

#include "core/grid.h"
#include "core/io/block.h"
#include "core/scene.h"
#include "eulerian/petsc.h"

namespace parallax::eulerian {

// A box of global indices [lo, hi) per axis.
struct IndexBox {
  std::array<int, 3> lo{0, 0, 0}, hi{1, 1, 1};
  bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
  long size() const;
  IndexBox intersect(const IndexBox& other) const;
};

// This rank's owned (or ghosted) index box of a DMDA.
IndexBox dmda_box(DM dm, bool ghosted);

template <class F>
void for_each(const IndexBox& b, F&& f) {
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) f(i, j, k);
}

// Flat offsets into a rank's array (owned or ghosted) that covers `box`, i fastest.
struct Strides {
  IndexBox box;
  std::array<long, 3> step{1, 1, 1};
  Strides() = default;
  explicit Strides(const IndexBox& b);
  long at(int i, int j, int k) const {
    return (k - box.lo[2]) * step[2] + (j - box.lo[1]) * step[1] + (i - box.lo[0]);
  }
};

// One axis of the grid, with one ghost cell on each side: mirrored at a boundary, wrapped when
// periodic. The axes beyond the grid's dimension are one inactive cell of unit width.
class Axis {
 public:
  Axis() = default;
  Axis(const std::vector<double>& faces, bool periodic, bool active);
  int n() const { return n_; }
  bool periodic() const { return periodic_; }
  bool active() const { return active_; }
  bool bounded() const { return active_ && !periodic_; }
  double lo() const { return face_[1]; }
  double hi() const { return face_[n_ + 1]; }
  double width(int i) const { return width_[i + 1]; }      // cells -1 .. n
  double centre(int i) const { return centre_[i + 1]; }    // cells -1 .. n
  double face(int i) const { return face_[i + 1]; }        // faces -1 .. n + 1
  double spacing(int i) const { return spacing_[i + 1]; }  // centre i-1 to centre i, faces 0 .. n
  // The cell 0 .. n - 1 whose faces bracket x (the first or last one for x outside the axis).
  int cell(double x) const;

 private:
  int n_ = 1;
  bool periodic_ = true, active_ = false;
  std::vector<double> width_, centre_, face_, spacing_;
};

// The multigrid hierarchy's rule (multigrid.cpp) for an axis of n cells: halved while n is even
// and at least 8. halvings: how many times that halves it on one rank.
inline bool halvable(PetscInt n) {
  return n % 2 == 0 && n >= 8;
}
int halvings(PetscInt n);
// Ownership ranges along an axis of n cells over `parts` ranks that keep the hierarchy `depth`
// levels deep, as on one rank: every count a multiple of 2^q, q = depth or the largest below it
// that keeps the largest rank within 10 % of the mean. Empty when no q >= 1 does (PETSc decides).
std::vector<PetscInt> coarsenable_counts(PetscInt n, PetscInt parts, int depth);

class Layout {
 public:
  // `slab_counts`, when given, fixes the cells each rank owns along the last axis (one rank across
  // the others): the slab decomposition of a distributed FFT.
  Layout(const CartesianGrid& grid, const Domain& domain, const std::vector<PetscInt>& slab_counts);

  int dim() const { return dim_; }
  const CartesianGrid& grid() const { return grid_; }
  const Axis& axis(int a) const { return axes_[a]; }
  DM cell_dm() const { return cells_; }
  DM face_dm() const { return faces_; }

  const IndexBox& owned_cells() const { return owned_cells_; }
  const IndexBox& ghost_cells() const { return ghost_cells_; }
  const IndexBox& owned_faces() const { return owned_faces_; }
  const IndexBox& ghost_faces() const { return ghost_faces_; }
  // The faces of component d whose velocity the momentum equation advances (interior faces of a
  // bounded axis, every face of a periodic one), within this rank's faces.
  IndexBox momentum_faces(int d) const;
  // All faces of component d in the domain (boundary faces included, ghost entries excluded).
  IndexBox domain_faces(int d) const;

  // Cross-section of a face of component d at transverse indices (the other axes' widths).
  double face_area(int d, int i, int j, int k) const;
  double cell_volume(int i, int j, int k) const;
  // Volume of the control volume of face (i, j, k) of component d (half cells at a boundary).
  double face_volume(int d, int i, int j, int k) const;
  // Position of the velocity component d of entry (i, j, k), and of cell centre (i, j, k).
  Vec face_point(int d, int i, int j, int k) const;
  Vec cell_point(int i, int j, int k) const;

  Block cell_block() const;
  Block face_block() const;
  long cell_count() const;

 private:
  int dim_ = 2;
  CartesianGrid grid_;
  std::array<Axis, 3> axes_;
  DmHandle cells_, faces_;
  IndexBox owned_cells_, ghost_cells_, owned_faces_, ghost_faces_;
};

}  // namespace parallax::eulerian
