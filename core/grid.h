#pragma once
// Structured grids and particle sets shared by the solvers and the I/O layer.
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/vec.h"

namespace parallax {

// A Cartesian grid, uniform or stretched per axis, in 2D (nz = 1) or 3D. Cells are indexed (i, j,
// k) with i fastest. faces[a] holds the n_a + 1 cell faces along axis a, increasing.
class CartesianGrid {
 public:
  CartesianGrid() = default;
  static CartesianGrid uniform(int dim, const Vec& lo, const Vec& hi,
                               const std::array<int, 3>& cells);
  // Stretched along each axis by a tanh map clustering cells at both ends; beta[a] = 0 keeps axis a
  // uniform, larger beta clusters more (the ratio of largest to smallest cell grows like cosh^2
  // beta).
  static CartesianGrid stretched(int dim, const Vec& lo, const Vec& hi,
                                 const std::array<int, 3>& cells,
                                 const std::array<double, 3>& beta);
  static CartesianGrid from_faces(int dim, std::array<std::vector<double>, 3> faces);

  int dim() const { return dim_; }
  int cells(int axis) const { return static_cast<int>(faces_[axis].size()) - 1; }
  std::size_t cell_count() const;
  const std::vector<double>& faces(int axis) const { return faces_[axis]; }
  double face(int axis, int i) const { return faces_[axis][i]; }
  double centre(int axis, int i) const { return 0.5 * (faces_[axis][i] + faces_[axis][i + 1]); }
  double width(int axis, int i) const { return faces_[axis][i + 1] - faces_[axis][i]; }
  double min_width() const;
  bool is_uniform(int axis, double rtol = 1e-12) const;
  Vec lo() const;
  Vec hi() const;

 private:
  int dim_ = 2;
  std::array<std::vector<double>, 3> faces_;
};

// The faces of one axis [lo, hi] graded toward a block [block_lo, block_hi]: cells of size about
// h inside the block, growing by `growth` per cell away from it up to h_max, the outer parts
// scaled to end on lo and hi exactly; the cell count is rounded up to a multiple of `multiple`
// (multigrid coarsening) by adding cells outside the block.
std::vector<double> graded_faces(double lo, double hi, double block_lo, double block_hi, double h,
                                 double growth, double h_max, int multiple);

// A curvilinear structured grid given by its node positions (label grids of the Lagrangian solver).
// Nodes (i, j, k), i fastest; xyz holds 3 components per node.
struct CurvilinearGrid {
  std::array<long, 3> nodes{1, 1, 1};
  std::vector<double> xyz;
  std::size_t node_count() const {
    return static_cast<std::size_t>(nodes[0] * nodes[1] * nodes[2]);
  }
};

// A set of particles as a structure of arrays: positions plus named scalar fields, one value each.
struct ParticleSet {
  std::vector<double> x, y, z;
  std::map<std::string, std::vector<double>> scalars;
  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
};

}  // namespace parallax
