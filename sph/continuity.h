#pragma once
// Continuity (seed notes §11.3.1.1) with delta-SPH density diffusion (Molteni & Colagrossi 2009)
// and the hydrostatic correction of Fourtakas et al. (2019):
//   drho_a/dt = sum_b m_b u_ab . grad_a W_ab + sum_w m_w (u_a - u_wall,w) . grad_a W_aw
//             + delta h c0 sum_b psi_ab . grad_a W_ab V_b,
//   psi_ab = 2 (rho^_b - rho^_a) (x_b - x_a) / r_ab^2,  rho^ = rho - rho_H(x),
// where rho_H is the hydrostatic density rho0 (1 + rho0 g.(x - x_ref) / B)^(1/gamma) under
// gravity (zero without): diffusing rho - rho_H leaves the hydrostatic stratification alone, the
// pairwise difference rho_H,b - rho_H,a being Fourtakas' rho^H_ba. With grad_a W_ab = G r_ab the
// diffusion term is -2 delta h c0 (rho^_b - rho^_a) G V_b: psi . grad W = 2 (rho^_b - rho^_a) G r^2
// / r^2 is finite at r = 0 with G, so the regularisation eta^2 is not needed. Walls enter through
// their prescribed velocity (no penetration) and take no part in the diffusion. With
// `Concentration` the same pass also sums shifting's grad C and div r (sph/shifting_sums.h) at
// these positions, with V = m / rho of this stage: one sweep fewer per step when the step's last
// sweep and the shift see the same positions (the two-stage Verlet).
#include "sph/particles.h"
#include "sph/sweep.h"

namespace parallax::sph {

struct NoDiffusion {
  void add(double&, double, double, double, double, double) const {}
};

struct DeltaSph {
  double coefficient;  // 2 delta h c0
  void add(double& d, double g, double, double rho_a, double rho_b, double volume_b) const {
    d -= coefficient * (rho_b - rho_a) * g * volume_b;
  }
};

template <class K, class Diffusion, bool Concentration = false>
class ContinuitySweep {
 public:
  static constexpr int D = K::dim;
  // Neighbour columns: mass, rho - rho_H, volume, then velocity (D); walls: mass, wall velocity,
  // and with Concentration the wall volume.
  enum : int { M, RHO, VOL, U };
  enum : int { MW, UW, VOLW = UW + D };
  static constexpr int fluid_columns = U + D, wall_columns = UW + D + (Concentration ? 1 : 0);
  struct Acc {
    double d;
    double grad_c[Concentration ? D : 1], div_r;
  };

  ContinuitySweep(const K& kernel, const Diffusion& diffusion, FluidParticles& fluid,
                  const WallParticles& walls)
      : kernel_(kernel), diffusion_(diffusion), drho_(fluid.drho.data()) {
    fluid_ = {fluid.mass.data(), fluid.rho_dynamic.data(), fluid.volume.data()};
    walls_ = {walls.mass.data()};
    for (int d = 0; d < D; ++d)
      fluid_[U + d] = fluid.u[d].data(), walls_[UW + d] = walls.u_wall[d].data();
    if constexpr (Concentration) {
      walls_[VOLW] = walls.volume.data();
      for (int d = 0; d < D; ++d) grad_c_[d] = fluid.grad_c[d].data();
      div_r_ = fluid.div_r.data();
    }
  }

  Columns<fluid_columns> fluid_data() const { return fluid_; }
  Columns<wall_columns> wall_data() const { return walls_; }
  Acc initialize(int) const { return Acc{}; }

  void fluid(Acc& acc, int a, int b, const double* dr, double r2, const double* const* nb) const {
    const double g = kernel_.g(r2);
    double ur = 0.0;
    for (int d = 0; d < D; ++d) ur += (fluid_[U + d][a] - nb[U + d][b]) * dr[d];
    acc.d += nb[M][b] * g * ur;
    diffusion_.add(acc.d, g, r2, fluid_[RHO][a], nb[RHO][b], nb[VOL][b]);
    if constexpr (Concentration) add_concentration(acc, g * nb[VOL][b], dr, r2);
  }

  void wall(Acc& acc, int a, int w, const double* dr, double r2, const double* const* nb) const {
    const double g = kernel_.g(r2);
    double ur = 0.0;
    for (int d = 0; d < D; ++d) ur += (fluid_[U + d][a] - nb[UW + d][w]) * dr[d];
    acc.d += nb[MW][w] * g * ur;
    if constexpr (Concentration) add_concentration(acc, g * nb[VOLW][w], dr, r2);
  }

  void update(int a, const Acc& acc) const {
    drho_[a] = acc.d;
    if constexpr (Concentration) {
      for (int d = 0; d < D; ++d) grad_c_[d][a] = acc.grad_c[d];
      div_r_[a] = acc.div_r;
    }
  }

 private:
  // As ConcentrationSweep: grad C += V_b G r_ab, div r -= V_b G r_ab^2.
  static void add_concentration(Acc& acc, double gv, const double* dr, double r2) {
    for (int d = 0; d < D; ++d) acc.grad_c[d] += gv * dr[d];
    acc.div_r -= gv * r2;
  }
  K kernel_;
  Diffusion diffusion_;
  double* drho_;
  double* grad_c_[D] = {};
  double* div_r_ = nullptr;
  Columns<fluid_columns> fluid_{};
  Columns<wall_columns> walls_{};
};

}  // namespace parallax::sph
