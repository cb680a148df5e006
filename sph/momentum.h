#pragma once
// Momentum (seed notes §11.3.1.2, the conservative form, with §11.3.2 viscosity; Adami et al.
// 2012 walls):
//   du_a/dt = - sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab + viscous_ab     (fluid b)
//             - sum_w m_w (p_a/rho_a^2 + p_w/rho_w^2) grad_a W_aw + viscous_aw     (wall dummies w)
//             + g + f,
// with p_w, rho_w extrapolated from the fluid (sph/wall_pressure.h) and the dummies' viscous
// velocity 2 u_wall - u~_w. The velocity seen here is the stage's predictor u_sweep. The sweep
// also counts each particle's neighbours inside the support (the interaction counter). With
// `Measured`, the part of each fluid particle's F due to the measured body's boundary particles
// is kept apart (fluid.body_force): minus its mass-weighted sum is the force on the body
// (momentum exchange, sph/body_forces.h); without, the loop has no such term. That part takes
// the pressures relative to the reference p_ref (the outflow's background): a uniform pressure
// exerts no net force on a closed body, but its discrete sum over a ring of boundary particles
// that does not match the fluid's lattice would (0.45 in C_D at p_ref = 2 rho0 U^2, D/20).
#include "sph/particles.h"
#include "sph/sweep.h"
#include "sph/viscosity.h"

namespace parallax::sph {

// `TensileControl` (the TIC of Sun, Colagrossi, Marrone & Zhang 2018, "Multi-resolution
// delta+-SPH with tensile instability control: towards high Reynolds number flows", Comput.
// Phys. Commun. 224:63-80):
// where a particle's pressure is negative, its pressure term takes the difference form
//   - sum_b m_b (p_b - p_a) / (rho_a rho_b) grad_a W_ab,
// which does not see the pressure's level: particles at negative pressure no longer attract each
// other into clumps (the tensile instability), without a background pressure, whose discrete
// sum over a disordered neighbourhood would push particles with a force unrelated to the flow.
// With fluid and dummy neighbours alike (a fluid particle at negative pressure would otherwise be
// pulled through a body's shoulder: 2D-2 at D/20, t = 0.09 s); elsewhere the conservative form
// is kept. Momentum is not exactly conserved where p < 0, so the measured body force is summed
// from the conservative (antisymmetric) pair forces whatever form moves the fluid.
template <class K, class Viscosity, bool Measured = false, bool TensileControl = false>
class MomentumSweep {
 public:
  static constexpr int D = K::dim;
  // Neighbour columns: mass, p/rho^2, rho, 1/rho, then velocity (D); walls add the viscous weight.
  enum : int { M, PR, RHO, IRHO, U };
  enum : int { MW, PRW, RHOW, IRHOW, WEIGHT, UW, BODY = UW + D };
  static constexpr int fluid_columns = U + D, wall_columns = UW + D + (Measured ? 1 : 0);
  struct Acc {
    double f[D];
    double neighbours;
    double fb[Measured ? D : 1];
    // The pressure term's pair factor as A + B p_b/rho_b^2 + C p_b/rho_b + E / rho_b, fixed by
    // the target: (p_a/rho_a^2, 1, 0, 0) in the conservative form, (0, 0, 1/rho_a, -p_a/rho_a)
    // in the difference form (TensileControl, p_a < 0); branch-free in the pair loop.
    double pa, pb, pb_rho, per_rho;
  };

  MomentumSweep(const K& kernel, const Viscosity& viscosity, FluidParticles& fluid,
                const WallParticles& walls, const double* acceleration, double p_ref = 0.0)
      : kernel_(kernel),
        viscosity_(viscosity),
        radius2_(kernel.radius() * kernel.radius()),
        p_ref_(p_ref) {
    fluid_ = {fluid.mass.data(), fluid.p_over_rho2.data(), fluid.rho.data(), fluid.inv_rho.data()};
    walls_ = {walls.mass.data(), walls.p_over_rho2.data(), walls.rho.data(), walls.inv_rho.data(),
              walls.viscous_weight.data()};
    for (int d = 0; d < D; ++d) {
      fluid_[U + d] = fluid.u_sweep[d].data();
      walls_[UW + d] = walls.u_viscous[d].data();
      force_[d] = fluid.force[d].data();
      accel_[d] = acceleration[d];
      if constexpr (Measured) body_force_[d] = fluid.body_force[d].data();
    }
    if constexpr (Measured) walls_[BODY] = walls.on_body.data();
  }

  Columns<fluid_columns> fluid_data() const { return fluid_; }
  Columns<wall_columns> wall_data() const { return walls_; }
  Acc initialize(int a) const {
    Acc acc{};
    acc.pa = fluid_[PR][a];
    acc.pb = 1.0;
    if constexpr (TensileControl) {
      if (fluid_[PR][a] < 0.0) {
        acc.pa = 0.0, acc.pb = 0.0;
        acc.pb_rho = fluid_[IRHO][a];
        acc.per_rho = -fluid_[PR][a] * fluid_[RHO][a];
      }
    }
    return acc;
  }

  // (p_a/rho_a^2 + p_b/rho_b^2), or (p_b - p_a)/(rho_a rho_b) under tensile control.
  static double pressure_factor(const Acc& acc, double pr_b, double rho_b, double inv_rho_b) {
    if constexpr (TensileControl) {
      return acc.pa + acc.pb * pr_b + acc.pb_rho * pr_b * rho_b + acc.per_rho * inv_rho_b;
    } else {
      return acc.pa + pr_b;
    }
  }

  void fluid(Acc& acc, int a, int b, const double* dr, double r2, const double* const* nb) const {
    const double g = kernel_.g(r2);
    double uab[D];
    for (int d = 0; d < D; ++d) uab[d] = fluid_[U + d][a] - nb[U + d][b];
    const double pressure = pressure_factor(acc, nb[PR][b], nb[RHO][b], nb[IRHO][b]) +
                            viscosity_.template pi<D>(uab, dr, r2, fluid_[RHO][a], nb[RHO][b]);
    const double mg = nb[M][b] * g;
    for (int d = 0; d < D; ++d) acc.f[d] -= mg * pressure * dr[d];
    if constexpr (Viscosity::has_laminar) {
      const double s = mg * viscosity_.laminar(fluid_[IRHO][a], nb[IRHO][b]);
      for (int d = 0; d < D; ++d) acc.f[d] += s * uab[d];
    }
    acc.neighbours += r2 < radius2_ ? 1.0 : 0.0;
  }

  void wall(Acc& acc, int a, int w, const double* dr, double r2, const double* const* nb) const {
    const double g = kernel_.g(r2);
    double uaw[D];
    for (int d = 0; d < D; ++d) uaw[d] = fluid_[U + d][a] - nb[UW + d][w];
    const double viscous =
        nb[WEIGHT][w] * viscosity_.template pi<D>(uaw, dr, r2, fluid_[RHO][a], nb[RHOW][w]);
    const double mg = nb[MW][w] * g;
    const double pressure = pressure_factor(acc, nb[PRW][w], nb[RHOW][w], nb[IRHOW][w]);
    double f[D];
    for (int d = 0; d < D; ++d) f[d] = -mg * (pressure + viscous) * dr[d];
    double viscous_f[D] = {};
    if constexpr (Viscosity::has_laminar) {
      const double s = mg * nb[WEIGHT][w] * viscosity_.laminar(fluid_[IRHO][a], nb[IRHOW][w]);
      for (int d = 0; d < D; ++d) viscous_f[d] = s * uaw[d], f[d] += viscous_f[d];
    }
    for (int d = 0; d < D; ++d) acc.f[d] += f[d];
    if constexpr (Measured) {
      // The pair force in the conservative (antisymmetric) form, whatever form moves the fluid:
      // the body's share of it is the force on the body.
      const double ia = fluid_[IRHO][a], iw = nb[IRHOW][w];
      const double conservative =
          fluid_[PR][a] + nb[PRW][w] - p_ref_ * (ia * ia + iw * iw) + viscous;
      for (int d = 0; d < D; ++d) {
        acc.fb[d] += nb[BODY][w] * (viscous_f[d] - mg * conservative * dr[d]);
      }
    }
    acc.neighbours += r2 < radius2_ ? 1.0 : 0.0;
  }

  // Returns the number of neighbours inside the support (itself excluded).
  double update(int a, const Acc& acc) const {
    for (int d = 0; d < D; ++d) force_[d][a] = acc.f[d] + accel_[d];
    if constexpr (Measured) {
      for (int d = 0; d < D; ++d) body_force_[d][a] = acc.fb[d];
    }
    return acc.neighbours - 1.0;
  }

 private:
  K kernel_;
  Viscosity viscosity_;
  double radius2_;
  double p_ref_;
  Columns<fluid_columns> fluid_{};
  Columns<wall_columns> walls_{};
  double* force_[D];
  double* body_force_[D] = {};
  double accel_[D];
};

}  // namespace parallax::sph
