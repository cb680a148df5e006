// Gravity as a potential force in the RATTLE kicks (terms.h): the potential energy of the region
// the fluid occupies,
//   V(X) = -rho int_Omega (g . X) J(X) da db = -rho sum_e int (g . X) det_xi(X) dxi deta,
// rather than the node sum -sum_n m_n g . X_n. Both agree on the continuous constraint manifold
// J = J0; on the discrete one (only weighted means of J - J0 vanish) the node sum makes the still
// water a saddle: its second variation on the kernel of G is rho g (int_surface dy^2 / 2 - int
// div(d) dy), and grid-scale modes whose div(d) the constraint does not see release energy at a
// rate ~ sqrt(g/h) (observed: an exponential blow-up of still water in a fraction of a second). For
// V above the div(d) terms cancel identically (null-Lagrangian identity for det), leaving rho g
// int_surface dy^2 / 2, the gravity-wave energy. The multiplier is then the pressure minus the
// hydrostatic part of the current position: p = p_dyn + rho g . X (p = 0 on the free surface
// remains the natural condition). The integrand is a polynomial of degree 5 per axis: 3 x 3 Gauss
// points integrate it exactly.
#include <fmt/format.h>

#include "core/parallel.h"
#include "lagrangian/terms.h"

namespace parallax::lagrangian {

namespace {

class Gravity : public KickTerm {
 public:
  Gravity(const LabelGrid& grid, const Vec& g, double density, ::Vec inverse_mass)
      : grid_(grid),
        g_(g),
        rho_(density),
        w_(inverse_mass),
        d_local_(local_vector(grid.nodes())),
        f_local_(local_vector(grid.nodes())),
        accel_(global_vector(grid.nodes())) {}

  void add_acceleration(const LabelState& s, ::Vec y, double scale) const override {
    acceleration(s.d);
    LAG_PETSC(VecAXPY(y, scale, accel_));
  }

  Term describe() const override {
    return {"gravity", fmt::format("g = ({:g}, {:g}) m/s^2: potential energy of the occupied "
                                   "region, in the RATTLE kicks",
                                   g_[0], g_[1])};
  }

  double potential_energy(const LabelState& s) const override {
    to_local(grid_.nodes(), s.d, d_local_);
    const DofArray d(grid_.nodes(), d_local_, false);
    const GaussTables& t = gauss_tables();
    const IndexRange& r = grid_.owned_elements();
    double e = 0.0;
    for (int ej = r.j0; ej < r.j1; ++ej) {
      for (int ei = r.i0; ei < r.i1; ++ei) {
        const Nodal2 x = grid_.positions(d, ei, ej);
        for (int g = 0; g < gauss_points; ++g) {
          const double gx = g_[0] * value(x.x, t.n[g]) + g_[1] * value(x.y, t.n[g]);
          e -= rho_ * t.weight[g] * gx * gradient_at(x, g).det();
        }
      }
    }
    return sum_all(e);
  }

 private:
  // accel_ = -W dV/dX.
  void acceleration(::Vec d_global) const {
    to_local(grid_.nodes(), d_global, d_local_);
    LAG_PETSC(VecSet(f_local_, 0.0));
    {
      const DofArray d(grid_.nodes(), d_local_, false), f(grid_.nodes(), f_local_, true);
      const IndexRange& r = grid_.owned_elements();
      for (int ej = r.j0; ej < r.j1; ++ej) {
        for (int ei = r.i0; ei < r.i1; ++ei) {
          const Nodal2 fe = element_force(grid_.positions(d, ei, ej));
          for (int l = 0; l < element_nodes; ++l) {
            double* fn = f(2 * ei + l % 3, 2 * ej + l / 3);
            fn[0] += fe.x[l];
            fn[1] += fe.y[l];
          }
        }
      }
    }
    LAG_PETSC(VecSet(accel_, 0.0));
    add_to_global(grid_.nodes(), f_local_, accel_);
    LAG_PETSC(VecPointwiseMult(accel_, accel_, w_));
  }

  // -dV_e/dX_l = rho sum_g w_g [g N_l det + (g . X) d(det)/dX_l].
  Nodal2 element_force(const Nodal2& x) const {
    const GaussTables& t = gauss_tables();
    Nodal2 f;
    for (int g = 0; g < gauss_points; ++g) {
      const Gradient F = gradient_at(x, g);
      const double det = F.det(), rw = rho_ * t.weight[g];
      const double gx = g_[0] * value(x.x, t.n[g]) + g_[1] * value(x.y, t.n[g]);
      for (int l = 0; l < element_nodes; ++l) {
        const double ddx = t.dxi[g][l] * F.y_eta - t.deta[g][l] * F.y_xi;
        const double ddy = F.x_xi * t.deta[g][l] - F.x_eta * t.dxi[g][l];
        f.x[l] += rw * (g_[0] * t.n[g][l] * det + gx * ddx);
        f.y[l] += rw * (g_[1] * t.n[g][l] * det + gx * ddy);
      }
    }
    return f;
  }

  const LabelGrid& grid_;
  Vec g_;
  double rho_;
  ::Vec w_;
  VecHandle d_local_, f_local_, accel_;
};

}  // namespace

std::unique_ptr<KickTerm> make_gravity(const LabelGrid& grid, const Vec& g, double density,
                                       ::Vec inverse_mass) {
  return std::make_unique<Gravity>(grid, g, density, inverse_mass);
}

}  // namespace parallax::lagrangian
