// The Lagrangian viscous term of seed notes §7.5 in weak form, Strang-split around RATTLE
// (terms.h).
#include <fmt/format.h>

#include <cmath>

#include "lagrangian/terms.h"

namespace parallax::lagrangian {

namespace {

class Viscosity : public SplitTerm {
 public:
  Viscosity(const LabelGrid& grid, double density, double nu, ::Vec inverse_mass)
      : grid_(grid),
        mu_(density * nu),
        nu_(nu),
        w_(inverse_mass),
        d_local_(local_vector(grid.nodes())),
        v_local_(local_vector(grid.nodes())),
        f_local_(local_vector(grid.nodes())),
        f0_(global_vector(grid.nodes())),
        f1_(global_vector(grid.nodes())),
        v0_(global_vector(grid.nodes())) {}

  // Heun: v1 = P(v + dt W F(v)), v2 = P(v + dt/2 W (F(v) + F(v1))).
  void advance(LabelState& s, double dt, const VelocityProjection& project) override {
    to_local(grid_.nodes(), s.d, d_local_);
    LAG_PETSC(VecCopy(s.v, v0_));
    acceleration(s.v, f0_);
    LAG_PETSC(VecAXPY(s.v, dt, f0_));
    project(s.v);
    acceleration(s.v, f1_);
    LAG_PETSC(VecCopy(v0_, s.v));
    LAG_PETSC(VecAXPY(s.v, 0.5 * dt, f0_));
    LAG_PETSC(VecAXPY(s.v, 0.5 * dt, f1_));
    project(s.v);
  }

  // The explicit bound: the largest eigenvalue of W K on an undeformed Q2 grid with lumped mass is
  // 24 nu / h^2 per axis (h the element size); Heun is stable for dt lambda <= 2.
  Term describe() const override {
    return {"viscous (Gerber)", fmt::format("weak form, Strang-split Heun, nu = {:g} m^2/s", nu_)};
  }

  double stable_dt() const override {
    const double h = std::min(grid_.element_width(), grid_.element_height(0));
    return 2.0 * h * h / (48.0 * nu_);
  }

 private:
  // out = W F(v) = -W mu K(X) v, X at the positions of d_local_.
  void acceleration(::Vec v, ::Vec out) {
    to_local(grid_.nodes(), v, v_local_);
    LAG_PETSC(VecSet(f_local_, 0.0));
    {
      const DofArray d(grid_.nodes(), d_local_, false), va(grid_.nodes(), v_local_, false);
      const DofArray f(grid_.nodes(), f_local_, true);
      const IndexRange& r = grid_.owned_elements();
      for (int ej = r.j0; ej < r.j1; ++ej) {
        for (int ei = r.i0; ei < r.i1; ++ei) {
          const Nodal2 fe = element_force(grid_.positions(d, ei, ej), grid_.values(va, ei, ej));
          for (int l = 0; l < element_nodes; ++l) {
            double* fn = f(2 * ei + l % 3, 2 * ej + l / 3);
            fn[0] += fe.x[l];
            fn[1] += fe.y[l];
          }
        }
      }
    }
    LAG_PETSC(VecSet(out, 0.0));
    add_to_global(grid_.nodes(), f_local_, out);
    LAG_PETSC(VecPointwiseMult(out, out, w_));
  }

  Nodal2 element_force(const Nodal2& x, const Nodal2& v) const {
    const GaussTables& t = gauss_tables();
    Nodal2 f;
    for (int g = 0; g < gauss_points; ++g) {
      const Gradient F = gradient_at(x, g), U = gradient_at(v, g);
      const double det = F.det();
      // K = adj(F) adj(F)^T / det(F), adj(F) = [[y_eta, -x_eta], [-y_xi, x_xi]].
      const double k11 = (F.y_eta * F.y_eta + F.x_eta * F.x_eta) / det;
      const double k12 = -(F.y_eta * F.y_xi + F.x_eta * F.x_xi) / det;
      const double k22 = (F.y_xi * F.y_xi + F.x_xi * F.x_xi) / det;
      const double wm = mu_ * t.weight[g];
      // K grad_xi u for each velocity component.
      const double gu_xi = k11 * U.x_xi + k12 * U.x_eta, gu_eta = k12 * U.x_xi + k22 * U.x_eta;
      const double gv_xi = k11 * U.y_xi + k12 * U.y_eta, gv_eta = k12 * U.y_xi + k22 * U.y_eta;
      for (int l = 0; l < element_nodes; ++l) {
        f.x[l] -= wm * (t.dxi[g][l] * gu_xi + t.deta[g][l] * gu_eta);
        f.y[l] -= wm * (t.dxi[g][l] * gv_xi + t.deta[g][l] * gv_eta);
      }
    }
    return f;
  }

  const LabelGrid& grid_;
  double mu_, nu_;
  ::Vec w_;
  VecHandle d_local_, v_local_, f_local_, f0_, f1_, v0_;
};

}  // namespace

std::unique_ptr<SplitTerm> make_viscosity(const LabelGrid& grid, double density, double nu,
                                          ::Vec inverse_mass) {
  return std::make_unique<Viscosity>(grid, density, nu, inverse_mass);
}

}  // namespace parallax::lagrangian
