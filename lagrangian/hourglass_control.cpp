// Hourglass control (terms.h): the potential energy of the pointwise volume error,
//   V_hg(X) = (kappa / 2) int (J(X) - J0)^2 da db,   kappa = C rho (g h + U^2),
// integrated with 4 x 4 Gauss points (J is of degree 3 per axis, so every mode of J - J0 is seen).
// Why: the vertex constraints hold weighted means of J - J0 only, so the kernel of G holds grid
// modes with a pointwise volume change, and the multiplier's geometric stiffness -int p det(grad d)
// is indefinite on them, with growth rates ~ sqrt(|grad p| K / rho) that rise with the grid
// wavenumber K (observed: Gerstner at kA = 0.3 tangled after 0.96, 0.63, 0.47 s on 8^2, 16^2, 32^2
// elements). The penalty gives them a restoring stiffness kappa K^2, which dominates when kappa K
// >> |grad p| (Gerstner: |grad p| ~ rho g kA, K ~ pi / h: C = 1 leaves a factor pi / kA). It
// vanishes on the exact solution (J = J0), keeps the step variational and symplectic, and enters
// the energy. (Flanagan & Belytschko 1981 control hourglass modes of Q1 elements with a similar
// stiffness.)
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "core/parallel.h"
#include "lagrangian/terms.h"

namespace parallax::lagrangian {

namespace {

struct Gauss4 {
  std::array<double, 16> weight{}, eta{};
  std::array<Nodal, 16> dxi{}, deta{};
};

const Gauss4& gauss4() {
  static const Gauss4 t = [] {
    const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(1.2));
    const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(1.2));
    const double s[4] = {-b, -a, a, b};
    const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
    const double w[4] = {wb, wa, wa, wb};
    Gauss4 g;
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 4; ++i) {
        const PointBasis p = point_basis(s[i], s[j]);
        g.weight[i + 4 * j] = w[i] * w[j];
        g.eta[i + 4 * j] = s[j];
        g.dxi[i + 4 * j] = p.dxi;
        g.deta[i + 4 * j] = p.deta;
      }
    }
    return g;
  }();
  return t;
}

class HourglassControl : public KickTerm {
 public:
  HourglassControl(const LabelGrid& grid, double kappa, std::function<double(double)> j0,
                   ::Vec inverse_mass)
      : grid_(grid),
        kappa_(kappa),
        w_(inverse_mass),
        d_local_(local_vector(grid.nodes())),
        f_local_(local_vector(grid.nodes())),
        accel_(global_vector(grid.nodes())) {
    // J0 depends on b only: its values on the 4 Gauss rows of every element row.
    for (int ej = 0; ej < grid.elements_b(); ++ej) {
      for (int q = 0; q < 4; ++q) {
        const double eta = gauss4().eta[4 * q];
        j0_rows_.push_back(j0(grid.element_b(ej) + 0.5 * grid.element_height(ej) * (eta + 1.0)));
      }
    }
  }

  void add_acceleration(const LabelState& s, ::Vec y, double scale) const override {
    acceleration(s.d);
    LAG_PETSC(VecAXPY(y, scale, accel_));
  }

  Term describe() const override {
    return {"hourglass control",
            fmt::format("(kappa/2) int (J - J0)^2, kappa = {:.4g} Pa", kappa_)};
  }

  double potential_energy(const LabelState& s) const override {
    to_local(grid_.nodes(), s.d, d_local_);
    const DofArray d(grid_.nodes(), d_local_, false);
    double e = 0.0;
    for_elements(d, [&](int, int, const Nodal2&, double area, int q, double err, const Gradient&) {
      e += 0.5 * kappa_ * gauss4().weight[q] * area * err * err;
    });
    return sum_all(e);
  }

 private:
  // f(ei, ej, X, (h_a h_b / 4), Gauss point, J - J0, dX/dxi) over the owned elements' Gauss points.
  template <class Body>
  void for_elements(const DofArray& d, Body&& f) const {
    const Gauss4& t = gauss4();
    const IndexRange& r = grid_.owned_elements();
    for (int ej = r.j0; ej < r.j1; ++ej) {
      const double hb = grid_.element_height(ej), area = 0.25 * grid_.element_width() * hb;
      for (int ei = r.i0; ei < r.i1; ++ei) {
        const Nodal2 x = grid_.positions(d, ei, ej);
        for (int q = 0; q < 16; ++q) {
          const Gradient F = gradient(x, t.dxi[q], t.deta[q]);
          const double j0 = j0_rows_[static_cast<std::size_t>(4 * ej + q / 4)];
          f(ei, ej, x, area, q, F.det() / area - j0, F);
        }
      }
    }
  }

  // accel_ = -W dV/dX, dV/dX_l = kappa sum_q w_q (J - J0) d(det_xi)/dX_l.
  void acceleration(::Vec d_global) const {
    to_local(grid_.nodes(), d_global, d_local_);
    LAG_PETSC(VecSet(f_local_, 0.0));
    {
      const DofArray d(grid_.nodes(), d_local_, false), f(grid_.nodes(), f_local_, true);
      const Gauss4& t = gauss4();
      for_elements(
          d, [&](int ei, int ej, const Nodal2&, double, int q, double err, const Gradient& F) {
            const double c = -kappa_ * t.weight[q] * err;
            for (int l = 0; l < element_nodes; ++l) {
              double* fn = f(2 * ei + l % 3, 2 * ej + l / 3);
              fn[0] += c * (t.dxi[q][l] * F.y_eta - t.deta[q][l] * F.y_xi);
              fn[1] += c * (F.x_xi * t.deta[q][l] - F.x_eta * t.dxi[q][l]);
            }
          });
    }
    LAG_PETSC(VecSet(accel_, 0.0));
    add_to_global(grid_.nodes(), f_local_, accel_);
    LAG_PETSC(VecPointwiseMult(accel_, accel_, w_));
  }

  const LabelGrid& grid_;
  double kappa_;
  std::vector<double> j0_rows_;
  ::Vec w_;
  VecHandle d_local_, f_local_, accel_;
};

}  // namespace

std::unique_ptr<KickTerm> make_hourglass_control(const LabelGrid& grid, double kappa,
                                                 std::function<double(double)> j0,
                                                 ::Vec inverse_mass) {
  return std::make_unique<HourglassControl>(grid, kappa, std::move(j0), inverse_mass);
}

}  // namespace parallax::lagrangian
