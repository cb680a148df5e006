#pragma once
// The spectral label grid of the vorticity scheme (cauchy_step.h): Fourier in the periodic label a
// (na equispaced nodes), Chebyshev in b (nb + 1 Gauss–Lobatto nodes from the bottom line b = -H_d,
// row 0, to the surface b = 0, row nb). The scheme's equations hold at nb Gauss rows between them
// (the staggered "cells", as the midpoints of a box scheme): the Chebyshev–Gauss points or the
// Legendre–Gauss points (RowPoints), where the operators below give a nodal field's value and its
// label derivatives. A field is a (nb + 1) x na matrix: row j is the label row b_j, column i the
// label a_i.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace parallax::lagrangian {

using Field = Eigen::MatrixXd;

// Where the interior equations hold in b: the zeros of the Chebyshev or of the Legendre
// polynomial of degree nb (validation/scripts/gerstner_stability.py compares the two).
enum class RowPoints { chebyshev, legendre };

class SpectralGrid {
 public:
  // dealias: products along a formed on nf >= 3 na / 2 points and projected back onto the na
  // Fourier modes (the 3/2 rule: no quadratic product aliases), instead of at the na nodes.
  SpectralGrid(int na, int nb, double a0, double length_a, double depth, RowPoints rows,
               bool dealias);

  int na() const { return na_; }
  std::string describe() const;  // the labels, the rows and the products, as built
  int nb() const { return nb_; }
  int rows() const { return nb_ + 1; }
  long node_count() const { return static_cast<long>(na_) * (nb_ + 1); }
  long cell_count() const { return static_cast<long>(na_) * nb_; }
  double length_a() const { return length_a_; }
  double depth() const { return depth_; }
  double a(int i) const { return a0_ + length_a_ * i / na_; }
  double b(int j) const { return b_[j]; }
  double gauss_b(int m) const { return bg_[m]; }
  // Area weight of the cell point (m, i): the Gauss quadrature weight in b times the a spacing.
  double weight(int m) const { return wg_[m] * length_a_ / na_; }
  // The smallest node spacing in a and in b.
  double spacing() const;

  // A nodal field at the Gauss rows (nb x na), and its label derivatives there.
  Field at_cells(const Field& f) const { return mi_ * f; }
  Field da_cells(const Field& f) const { return mi_ * f * fa_.transpose(); }
  Field db_cells(const Field& f) const { return dg_ * f; }
  // The product of two fields row by row along a: at the nodes, or dealiased (3/2 rule).
  Field product(const Field& f, const Field& g) const;
  // The matrix of v -> product(c, op v) for an operator op from the nodes to the rows of c
  // (flattened row-major, as da_matrix): diag(c) op, or its dealiased form.
  Eigen::MatrixXd times(const Field& c, const Eigen::MatrixXd& op) const;
  // The label gradient of the map (a + x, b + y) at the Gauss rows, x and y its displacements.
  struct Gradient {
    Field xa, xb, ya, yb;
  };
  Gradient gradient(const Field& x, const Field& y) const {
    return {da_cells(x).array() + 1.0, db_cells(x), da_cells(y), db_cells(y).array() + 1.0};
  }
  // Label derivatives at the nodes.
  Field da_nodes(const Field& f) const { return f * fa_.transpose(); }
  Field db_nodes(const Field& f) const { return dl_ * f; }
  // The nodal operators as dense matrices on nodes flattened row-major (n = j na + i), the cells
  // as c = m na + i: d/da and d/db at the cells, and d/da along the surface row.
  const Eigen::MatrixXd& da_matrix() const { return da_full_; }
  const Eigen::MatrixXd& fourier_derivative() const { return fa_; }  // na x na, d/da on a row
  const Eigen::MatrixXd& db_matrix() const { return db_full_; }
  // p with dp/db = g at the nodes and p = 0 on the surface row (column by column).
  Field integrate_down(const Field& g) const;

  // The interpolant of a nodal field at the label (a, b), with its label derivatives.
  struct Point {
    double value, da, db;
  };
  Point evaluate(const Field& f, double a, double b) const;
  // The Fourier modes of one row (cos and sin coefficients of mode 1), for the phase monitor.
  std::complex<double> first_mode(const Eigen::RowVectorXd& row) const;

 private:
  int na_, nb_;
  double a0_, length_a_, depth_;
  bool dealias_ = false;
  RowPoints rows_ = RowPoints::legendre;
  Eigen::MatrixXd fine_, coarse_;  // nodes -> nf points along a, and back onto the na modes
  std::vector<double> b_, bg_, wg_, s_, wb_;  // nodes, Gauss rows, weights, Lobatto s, barycentric
  Eigen::MatrixXd fa_, mi_, dg_, dl_, da_full_, db_full_;
  Eigen::PartialPivLU<Eigen::MatrixXd> integrator_;
};

}  // namespace parallax::lagrangian
