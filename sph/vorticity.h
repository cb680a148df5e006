#pragma once
// The vorticity of each fluid particle from the renormalised velocity gradient (Bonet & Lok 1999,
// CMAME 180:97): grad u_a = G B^-1 with G = sum_b V_b (u_b - u_a) grad_a W_ab^T and
// B = sum_b V_b (x_b - x_a) grad_a W_ab^T, exact for a linear field on any arrangement (the plain
// sum G alone is off by B's departure from -I, a constant 6 % in the enstrophy on the lattice at
// h = 1.3 dx however fine). Its squared magnitude |w_a|^2 is written to `out`. Only the fluid's
// own neighbours: the enstrophy is monitored on periodic boxes, which have no walls.
#include <Eigen/Dense>

#include "sph/particles.h"
#include "sph/sweep.h"

namespace parallax::sph {

template <class K>
class VorticitySweep {
 public:
  static constexpr int D = K::dim;
  static constexpr int W = D == 3 ? 3 : 1;  // components of the vorticity
  enum : int { VOL, U0 };                   // neighbour columns: volume, then the velocity
  static constexpr int fluid_columns = 1 + D, wall_columns = 1;
  struct Acc {
    double u[D], g[D][D], b[D][D];
  };

  VorticitySweep(const K& kernel, const FluidParticles& fluid, const WallParticles& walls,
                 double* out)
      : kernel_(kernel), walls_{walls.volume.data()}, out_(out) {
    fluid_[VOL] = fluid.volume.data();
    for (int d = 0; d < D; ++d) fluid_[U0 + d] = u_[d] = fluid.u[d].data();
  }

  Columns<1 + D> fluid_data() const { return fluid_; }
  Columns<1> wall_data() const { return walls_; }
  Acc initialize(int a) const {
    Acc acc{};
    for (int d = 0; d < D; ++d) acc.u[d] = u_[d][a];
    return acc;
  }

  void fluid(Acc& acc, int, int b, const double* dr, double r2, const double* const* nb) const {
    // grad_a W_ab = g(r2) (x_a - x_b) = g dr
    const double gv = kernel_.g(r2) * nb[VOL][b];
    for (int i = 0; i < D; ++i) {
      const double du = nb[U0 + i][b] - acc.u[i];
      for (int j = 0; j < D; ++j) {
        acc.g[i][j] += gv * du * dr[j];
        acc.b[i][j] -= gv * dr[i] * dr[j];
      }
    }
  }
  void wall(Acc&, int, int, const double*, double, const double* const*) const {}

  void update(int a, const Acc& acc) const {
    Eigen::Matrix<double, D, D> g, b;
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) g(i, j) = acc.g[i][j], b(i, j) = acc.b[i][j];
    }
    const Eigen::Matrix<double, D, D> grad = g * b.inverse();  // grad(i, j) = du_i / dx_j
    double w2 = 0.0;
    for (int c = 0; c < W; ++c) {
      // w_c = d_j u_i - d_i u_j with (c, j, i) cyclic; in 2D w = d_x v - d_y u
      const int i = D == 3 ? (c + 2) % 3 : 1, j = D == 3 ? (c + 1) % 3 : 0;
      const double w = grad(i, j) - grad(j, i);
      w2 += w * w;
    }
    out_[a] = w2;
  }

 private:
  K kernel_;
  Columns<1 + D> fluid_;
  Columns<1> walls_;
  const double* u_[D];
  double* out_;
};

}  // namespace parallax::sph
