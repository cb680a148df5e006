#pragma once
// Kernel interpolation at arbitrary points (seed notes §11.2, Remark 11.1, Shepard 1968):
//   u(x) = sum_b V_b u_b W(x - x_b) / sum_b V_b W(x - x_b)   over fluid particles and wall dummies
//   (the dummies with their viscous velocity, so that a no-slip wall is interpolated as one);
//   C(x) = sum_b V_b W(x - x_b)  over fluid particles only: the fluid fraction, 1 inside, 1/2 on a
//   free surface, 0 outside.
#include "sph/particles.h"
#include "sph/sweep.h"

namespace parallax::sph {

template <class K>
class ShepardVelocity {
 public:
  static constexpr int D = K::dim;
  enum : int { VOL, U };  // neighbour columns: volume, then velocity (D)
  static constexpr int fluid_columns = U + D, wall_columns = U + D;
  struct Acc {
    double w, wf, u[D];
  };
  ShepardVelocity(const K& kernel, const FluidParticles& fluid, const WallParticles& walls)
      : kernel_(kernel), fluid_{fluid.volume.data()}, walls_{walls.volume.data()} {
    for (int d = 0; d < D; ++d) {
      fluid_[U + d] = fluid.u[d].data();
      walls_[U + d] = walls.u_viscous[d].data();
    }
  }
  Columns<fluid_columns> fluid_data() const { return fluid_; }
  Columns<wall_columns> wall_data() const { return walls_; }
  Acc initialize(int) const { return Acc{}; }
  void fluid(Acc& acc, int, int b, const double*, double r2, const double* const* nb) const {
    const double vw = nb[VOL][b] * kernel_.w(r2);
    acc.wf += vw;
    add(acc, vw, nb, b);
  }
  void wall(Acc& acc, int, int w, const double*, double r2, const double* const* nb) const {
    add(acc, nb[VOL][w] * kernel_.w(r2), nb, w);
  }

 private:
  static void add(Acc& acc, double vw, const double* const* nb, int b) {
    acc.w += vw;
    for (int d = 0; d < D; ++d) acc.u[d] += vw * nb[U + d][b];
  }
  K kernel_;
  Columns<fluid_columns> fluid_;
  Columns<wall_columns> walls_;
};

// The fluid's own pressure and velocity at a point, Shepard-normalised over fluid particles only
// (no wall dummies, no open-boundary buffer particles: `zone`, when given, is 0 for the fluid):
//   f(x) = sum_b V_b f_b W(x - x_b) / sum_b V_b W(x - x_b).
// Used where a state is extrapolated from the fluid: buffer particles' mirror points, the body's
// surface stresses.
template <class K>
class FluidState {
 public:
  static constexpr int D = K::dim;
  enum : int { VOL, P, U };
  static constexpr int fluid_columns = U + D;
  struct Acc {
    double w, p, u[D];
  };
  FluidState(const K& kernel, const FluidParticles& fluid, const double* zone)
      : kernel_(kernel), fluid_{fluid.volume.data(), fluid.p.data()}, zone_(zone) {
    for (int d = 0; d < D; ++d) fluid_[U + d] = fluid.u[d].data();
  }
  Columns<fluid_columns> fluid_data() const { return fluid_; }
  Acc initialize(int) const { return Acc{}; }
  void fluid(Acc& acc, int, int b, const double*, double r2, const double* const* nb) const {
    if (zone_ && zone_[b] != 0.0) return;
    const double vw = nb[VOL][b] * kernel_.w(r2);
    acc.w += vw;
    acc.p += vw * nb[P][b];
    for (int d = 0; d < D; ++d) acc.u[d] += vw * nb[U + d][b];
  }

 private:
  K kernel_;
  Columns<fluid_columns> fluid_;
  const double* zone_;
};

template <class K>
class FluidFraction {
 public:
  enum : int { VOL };
  static constexpr int fluid_columns = 1;
  struct Acc {
    double c;
  };
  FluidFraction(const K& kernel, const FluidParticles& fluid)
      : kernel_(kernel), fluid_{fluid.volume.data()} {}
  Columns<1> fluid_data() const { return fluid_; }
  Acc initialize(int) const { return Acc{}; }
  void fluid(Acc& acc, int, int b, const double*, double r2, const double* const* nb) const {
    acc.c += nb[VOL][b] * kernel_.w(r2);
  }

 private:
  K kernel_;
  Columns<1> fluid_;
};

}  // namespace parallax::sph
