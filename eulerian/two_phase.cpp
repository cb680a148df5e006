#include "eulerian/two_phase.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/analytic/gerstner.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/scales.h"
#include "eulerian/projection.h"

namespace parallax::eulerian {

TwoFluids TwoFluids::from(const Scene& scene) {
  TwoFluids f;
  const UpperFluid upper = scene.fluid.upper();
  f.rho_l = scene.fluid.density;
  f.rho_g = upper.density;
  f.mu_l = scene.fluid.viscous() ? f.rho_l * *scene.fluid.viscosity : 0.0;
  f.mu_g = upper.viscosity ? f.rho_g * *upper.viscosity : 0.0;
  return f;
}

namespace {

// The liquid's fraction of a cell box under the scene's initial state.
std::function<double(const Vec&, const Vec&)> initial_fraction(const Scene& scene) {
  const int dim = scene.domain.dim;
  std::function<double(const Vec&)> inside;
  if (const auto* w = scene.initial_as<StandingWaveState>()) {
    const double k = 2.0 * std::numbers::pi / w->wavelength, x0 = scene.domain.lo[0];
    const StandingWaveState wave = *w;
    inside = [=](const Vec& x) {
      return x[1] - (wave.level + wave.amplitude * std::cos(k * (x[0] - x0)));
    };
  } else if (const auto* c = scene.initial_as<ColumnState>()) {
    const ColumnState column = *c;
    inside = [=](const Vec& x) {
      double d = -INFINITY;  // > 0 outside the box
      for (int a = 0; a < dim; ++a) {
        d = std::max(d, std::max(column.lo[a] - x[a], x[a] - column.hi[a]));
      }
      return d;
    };
  } else if (const auto* h = scene.initial_as<HydrostaticState>()) {
    const double top = scene.domain.lo[1] + h->depth;
    inside = [=](const Vec& x) { return x[1] - top; };
  } else if (const auto* drop = scene.initial_as<DropState>()) {
    const DropState ball = *drop;
    inside = [=](const Vec& x) { return (x - ball.center).norm() - ball.radius; };
  } else if (scene.initial_as<GerstnerState>()) {
    const Gerstner wave = Gerstner::from_scene(scene);
    inside = [wave](const Vec& x) { return x[1] - wave.surface_elevation(x[0], 0.0); };
  } else {
    throw InputError(
        fmt::format("{}: the two-phase Eulerian solver starts from 'standing_wave', 'column', "
                    "'hydrostatic' or 'gerstner', not '{}'",
                    scene.file, initial_name(scene.initial)));
  }
  return [inside, dim](const Vec& lo, const Vec& hi) {
    return sampled_fraction(inside, lo, hi, dim, dim == 2 ? 10 : 6);
  };
}

// mu on the edge whose cell above along both axes is c0: the harmonic mixture at the mean c of its
// four cells, 1 / mu = c / mu_l + (1 - c) / mu_g (the effective viscosity of layers sheared
// along their interface; zero when one fluid is inviscid and both are present).
double edge_viscosity(const TwoFluids& f, const double* c, long c0, long cd, long ca) {
  const double ce = 0.25 * (c[c0] + c[c0 - cd] + c[c0 - ca] + c[c0 - cd - ca]);
  if (ce >= 1.0) return f.mu_l;
  if (ce <= 0.0) return f.mu_g;
  if (f.mu_l <= 0.0 || f.mu_g <= 0.0) return 0.0;
  return 1.0 / (ce / f.mu_l + (1.0 - ce) / f.mu_g);
}

}  // namespace

TwoPhaseStepper::TwoPhaseStepper(const Scene& scene, const Layout& layout,
                                 const BoundaryConditions& bc, const Settings& settings)
    : scene_(scene),
      layout_(layout),
      bc_(bc),
      settings_(settings),
      fluids_(TwoFluids::from(scene)),
      vof_(layout),
      advection_(layout),
      poisson_(make_variable_poisson(layout, bc)),
      velocity_scale_(velocity_scale(scene)) {
  if (scene.gravity) gravity_ = *scene.gravity;
  PX_PETSC(DMCreateGlobalVector(layout.face_dm(), u_.out()));
  PX_PETSC(DMCreateLocalVector(layout.face_dm(), u_local_.out()));
  PX_PETSC(VecZeroEntries(u_local_));
  tendency_ = duplicate(u_);
  beta_local_ = duplicate(u_local_);
  PX_PETSC(DMCreateGlobalVector(layout.cell_dm(), p_.out()));
  dp_ = duplicate(p_);
  rhs_ = duplicate(p_);
  div_ = duplicate(p_);
  c_old_local_ = duplicate(vof_.fraction_local());
  if (scene.fluid.surface_tension) {
    sigma_ = *scene.fluid.surface_tension;
    kappa_ = duplicate(vof_.fraction());
    kappa_local_ = duplicate(vof_.fraction_local());
  }
  if (fluids_.viscous()) {
    viscous_now_.assign(static_cast<std::size_t>(layout.owned_faces().size() * layout.dim()), 0.0);
    viscous_before_ = viscous_now_;
  }
}

std::vector<Term> TwoPhaseStepper::terms() const {
  std::vector<Term> t = {
      {"volume of fluid", vof_.describe()},
      {"two fluids", fmt::format("liquid {:g} kg/m^3 below, {:g} kg/m^3 above; face density from "
                                 "the mean c of its two cells",
                                 fluids_.rho_l, fluids_.rho_g)},
      {"convection", advection_.describe() + " (non-conservative u . grad u)"},
      {"pressure projection",
       fmt::format("Chorin, variable density: Poisson by {}, max h|div u|/U <= {:g}",
                   poisson_->describe(), settings_.divergence_tolerance)}};
  if (fluids_.viscous()) {
    t.push_back({"viscous stress",
                 fmt::format("div(2 mu D u) / rho, explicit Adams–Bashforth 2; mu = {:g} and {:g} "
                             "Pa s, harmonic on the edges",
                             fluids_.mu_l, fluids_.mu_g)});
  }
  if (scene_.gravity) {
    t.push_back({"gravity", fmt::format("g = ({:g}, {:g}) m/s^2", gravity_[0], gravity_[1])});
  }
  if (sigma_) {
    t.push_back(
        {"surface tension",
         fmt::format("sigma = {:g} N/m, balanced-force CSF, height-function curvature", *sigma_)});
  }
  return t;
}

void TwoPhaseStepper::refresh(double t) {
  PX_PETSC(DMGlobalToLocal(layout_.face_dm(), u_, INSERT_VALUES, u_local_));
  WriteArray u(u_local_);
  bc_.fill(u.data(), t);
}

void TwoPhaseStepper::initialise() {
  t_ = 0.0;
  previous_dt_ = 0.0;
  vof_.set(initial_fraction(scene_));
  PX_PETSC(VecZeroEntries(u_));
  PX_PETSC(VecZeroEntries(p_));
  if (scene_.initial_as<GerstnerState>()) {
    // The exact velocity on the faces below the surface, the air above at rest; projected once
    // with the densities of the start (the jump across the surface is not solenoidal).
    const Gerstner wave = Gerstner::from_scene(scene_);
    {
      WriteArray u(u_);
      const int dim = layout_.dim();
      const Strides owned(layout_.owned_faces());
      for_each(layout_.owned_faces(), [&](int i, int j, int k) {
        for (int d = 0; d < dim; ++d) {
          const Vec x = layout_.face_point(d, i, j, k);
          if (x[1] < wave.surface_elevation(x[0], 0.0)) {
            u[owned.at(i, j, k) * dim + d] = wave.velocity(x, 0.0)[d];
          }
        }
      });
    }
    {
      ReadArray c(vof_.fraction_local());
      WriteArray beta(beta_local_);
      face_coefficient(c.data(), c.data(), beta.data());
    }
    refresh(0.0);
    project(1.0, settings_.divergence_tolerance * velocity_scale_);
    PX_PETSC(VecZeroEntries(p_));
  }
  VecHandle start_velocity = duplicate(u_);
  PX_PETSC(VecCopy(u_, start_velocity));
  // The hydrostatic pressure of the initial fluids: the projection of u* = g over a unit step,
  // so that beta G p = g wherever the layers allow it (to 1e-9 of g; the steps' increments
  // take the rest).
  if (scene_.gravity) {
    {
      ReadArray c(vof_.fraction_local());
      WriteArray beta(beta_local_);
      face_coefficient(c.data(), c.data(), beta.data());
    }
    PX_PETSC(VecZeroEntries(u_));
    {
      WriteArray u(u_);
      const int dim = layout_.dim();
      const Strides owned(layout_.owned_faces());
      for (int d = 0; d < dim; ++d) {
        for_each(layout_.momentum_faces(d),
                 [&](int i, int j, int k) { u[owned.at(i, j, k) * dim + d] = gravity_[d]; });
      }
    }
    PX_PETSC(DMGlobalToLocal(layout_.face_dm(), u_, INSERT_VALUES, u_local_));
    {
      WriteArray u(u_local_);
      bc_.fill_homogeneous(u.data());
    }
    project(1.0, 1e-9 * scene_.gravity->norm());
  }
  PX_PETSC(VecCopy(start_velocity, u_));
  refresh(0.0);
  stats_ = TwoPhaseStatistics{};
}

void TwoPhaseStepper::viscous_stress(const double* u, const double* c,
                                     std::vector<double>& out) const {
  const int dim = layout_.dim();
  const Strides faces(layout_.ghost_faces()), owned(layout_.owned_faces()), cells(vof_.ghost_box());
  auto mu = [&](long cell) { return fluids_.viscosity(c[cell]); };
  for (int d = 0; d < dim; ++d) {
    const Axis& ad = layout_.axis(d);
    const long sd = faces.step[d] * dim, cd = cells.step[d];
    for_each(layout_.momentum_faces(d), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const long f = faces.at(i, j, k) * dim, cell = cells.at(i, j, k);
      // Normal stress 2 mu du_d/dx_d in the cells on both sides of the face.
      const double upper = 2.0 * mu(cell) * (u[f + sd + d] - u[f + d]) / ad.width(idx[d]);
      const double lower = 2.0 * mu(cell - cd) * (u[f + d] - u[f - sd + d]) / ad.width(idx[d] - 1);
      double sum = (upper - lower) / ad.spacing(idx[d]);
      // Shear stress mu (du_d/dx_a + du_a/dx_d) on the edges above and below along a.
      for (int a = 0; a < dim; ++a) {
        if (a == d) continue;
        const Axis& aa = layout_.axis(a);
        const long sa = faces.step[a] * dim, ca = cells.step[a];
        auto edge_mu = [&](long c0) { return edge_viscosity(fluids_, c, c0, cd, ca); };
        const double tau_up =
            edge_mu(cell + ca) * ((u[f + sa + d] - u[f + d]) / aa.spacing(idx[a] + 1) +
                                  (u[f + sa + a] - u[f + sa - sd + a]) / ad.spacing(idx[d]));
        const double tau_down = edge_mu(cell) * ((u[f + d] - u[f - sa + d]) / aa.spacing(idx[a]) +
                                                 (u[f + a] - u[f - sd + a]) / ad.spacing(idx[d]));
        sum += (tau_up - tau_down) / aa.width(idx[a]);
      }
      const double c_face = 0.5 * (c[cell] + c[cell - cd]);
      out[static_cast<std::size_t>(owned.at(i, j, k) * dim + d)] = sum / fluids_.density(c_face);
    });
  }
}

void TwoPhaseStepper::add_viscous(double dt, double* out) {
  {
    ReadArray u(u_local_), c(c_old_local_);
    viscous_stress(u.data(), c.data(), viscous_now_);
  }
  const double r = previous_dt_ > 0.0 ? dt / previous_dt_ : 0.0;
  const double now = 1.0 + 0.5 * r, before = 0.5 * r;
  const int dim = layout_.dim();
  const Strides owned(layout_.owned_faces());
  for (int d = 0; d < dim; ++d) {
    for_each(layout_.momentum_faces(d), [&](int i, int j, int k) {
      const auto n = static_cast<std::size_t>(owned.at(i, j, k) * dim + d);
      out[n] += dt * (now * viscous_now_[n] - before * viscous_before_[n]);
    });
  }
  std::swap(viscous_now_, viscous_before_);
}

void TwoPhaseStepper::face_coefficient(const double* c_old, const double* c_new,
                                       double* beta) const {
  const int dim = layout_.dim();
  const Strides faces(layout_.ghost_faces()), cells(vof_.ghost_box());
  const IndexBox& box = vof_.ghost_box();
  for_each(layout_.ghost_faces(), [&](int i, int j, int k) {
    const long cell = cells.at(i, j, k), f = faces.at(i, j, k) * dim;
    const int idx[3] = {i, j, k};
    for (int d = 0; d < dim; ++d) {
      // The cell below the face along d: inside the VOF's ghosted box for every face.
      if (idx[d] - 1 < box.lo[d] || idx[d] >= box.hi[d]) {
        beta[f + d] = 1.0 / fluids_.density(0.5 * (c_old[cell] + c_new[cell]));
        continue;
      }
      const long below = cell - cells.step[d];
      const double c = 0.25 * (c_old[cell] + c_new[cell] + c_old[below] + c_new[below]);
      beta[f + d] = 1.0 / fluids_.density(c);
    }
  });
}

void TwoPhaseStepper::advance(double dt) {
  const int dim = layout_.dim();
  PX_PETSC(VecCopy(vof_.fraction_local(), c_old_local_));
  {
    ReadArray u(u_local_);
    vof_.advect(u.data(), dt);
  }
  // beta = 1 / rho_f at c^{n+1/2}: the old pressure's gradient and the projection's.
  {
    ReadArray c_old(c_old_local_), c_new(vof_.fraction_local());
    WriteArray beta(beta_local_);
    face_coefficient(c_old.data(), c_new.data(), beta.data());
  }
  PX_PETSC(VecZeroEntries(tendency_));
  {
    WriteArray tend(tendency_);
    {
      const VecHandle p_local = local_cells(p_);
      ReadArray beta(beta_local_), p(p_local);
      add_gradient(layout_, p.data(), -dt, tend.data(), beta.data());
    }
    {
      ReadArray u(u_local_);
      advection_.add_explicit(u.data(), dt, tend.data());
    }
    if (fluids_.viscous()) add_viscous(dt, tend.data());
    if (sigma_) {
      curvature();
      ReadArray beta(beta_local_);
      add_surface_tension(dt, beta.data(), tend.data());
    }
    if (scene_.gravity) {
      const Strides owned(layout_.owned_faces());
      for (int d = 0; d < dim; ++d) {
        if (gravity_[d] == 0.0) continue;
        for_each(layout_.momentum_faces(d), [&](int i, int j, int k) {
          tend[owned.at(i, j, k) * dim + d] += dt * gravity_[d];
        });
      }
    }
  }
  // u* = u^n + tendency on the momentum faces; the boundary values at t + dt.
  {
    WriteArray u(u_);
    ReadArray ul(u_local_), tend(tendency_);
    copy_owned_faces(layout_, ul.data(), u.data());
    const Strides owned(layout_.owned_faces());
    for (int d = 0; d < dim; ++d) {
      for_each(layout_.momentum_faces(d), [&](int i, int j, int k) {
        const long n = owned.at(i, j, k) * dim + d;
        u[n] += tend[n];
      });
    }
  }
  refresh(t_ + dt);
  {
    WriteArray ul(u_local_);
    bc_.extrapolate_outflow(ul.data());
  }
  // M_beta dp = -V D u* / dt; u = u* - dt beta G dp, p += dp.
  const int its = project(dt, settings_.divergence_tolerance * velocity_scale_ / dt);
  t_ += dt;
  previous_dt_ = dt;
  refresh(t_);
  measure();
  ++stats_.steps;
  stats_.poisson_iterations = its;
  stats_.poisson_iterations_sum += its;
  stats_.poisson_iterations_max = std::max(stats_.poisson_iterations_max, its);
  stats_.divergence_max = std::max(stats_.divergence_max, stats_.divergence);
}

// p on the cell DMDA's ghosted array.
VecHandle TwoPhaseStepper::local_cells(PetscVec p) const {
  VecHandle local;
  PX_PETSC(DMCreateLocalVector(layout_.cell_dm(), local.out()));
  PX_PETSC(DMGlobalToLocal(layout_.cell_dm(), p, INSERT_VALUES, local));
  return local;
}

int TwoPhaseStepper::project(double dt, double tolerance) {
  {
    ReadArray beta(beta_local_);
    poisson_->set_coefficient(beta.data());
  }
  {
    ReadArray ul(u_local_);
    WriteArray rhs(rhs_);
    divergence(layout_, ul.data(), rhs.data());
    const Strides at(layout_.owned_cells());
    for_each(layout_.owned_cells(), [&](int i, int j, int k) {
      rhs[at.at(i, j, k)] *= -layout_.cell_volume(i, j, k) / dt;
    });
  }
  PX_PETSC(VecZeroEntries(dp_));
  const int its = poisson_->solve(rhs_, dp_, tolerance);
  {
    const VecHandle dp_local = local_cells(dp_);
    ReadArray ul(u_local_), beta(beta_local_), dp(dp_local);
    WriteArray u(u_);
    correct_velocity(layout_, bc_, ul.data(), dp.data(), dt, u.data(), beta.data());
  }
  PX_PETSC(VecAXPY(p_, 1.0, dp_));
  return its;
}

void TwoPhaseStepper::measure() {
  const int dim = layout_.dim();
  ReadArray ul(u_local_);
  WriteArray dv(div_);
  divergence(layout_, ul.data(), dv.data());
  const Strides at(layout_.owned_cells());
  double worst = 0.0;
  for_each(layout_.owned_cells(), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    double h = INFINITY;
    for (int a = 0; a < dim; ++a) h = std::min(h, layout_.axis(a).width(idx[a]));
    worst = std::max(worst, h * std::abs(dv[at.at(i, j, k)]));
  });
  stats_.divergence = max_all(worst) / velocity_scale_;
}

void TwoPhaseStepper::curvature() {
  const Layout& l = layout_;
  {
    ReadArray c(vof_.fraction_local());
    WriteArray kappa(kappa_);
    const Strides at(vof_.ghost_box()), owned(layout_.owned_cells());
    const double hx = l.axis(0).width(0), hy = l.axis(1).width(0);
    for_each(layout_.owned_cells(), [&](int i, int j, int k) {
      const long n = at.at(i, j, k);
      double& out = kappa[owned.at(i, j, k)];
      out = NAN;
      if (c[n] <= 1e-12 || c[n] >= 1.0 - 1e-12) return;
      // Youngs' normal decides the heights' direction: along y where |dc/dy| >= |dc/dx|.
      const long sx = at.step[0], sy = at.step[1];
      double mx = 0.0, my = 0.0;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const double w = (2 - std::abs(di)) * (2 - std::abs(dj));
          mx -= w * di * c[n + di * sx + dj * sy];
          my -= w * dj * c[n + di * sx + dj * sy];
        }
      }
      const bool vertical = std::abs(my) >= std::abs(mx);
      const long along = vertical ? sy : sx, across = vertical ? sx : sy;
      const double h_along = vertical ? hy : hx, h_across = vertical ? hx : hy;
      // Liquid at the low end of the columns where the normal (minus grad c) points up them.
      const bool low_full = (vertical ? my : mx) > 0.0;
      double height[3];
      for (int m = -1; m <= 1; ++m) {
        const long base = n + m * across;
        const double first = c[base - 3 * along], last = c[base + 3 * along];
        const double full = low_full ? first : last, empty = low_full ? last : first;
        if (full < 1.0 - 1e-6 || empty > 1e-6) return;  // the column does not close
        double sum = 0.0;
        for (int s = -3; s <= 3; ++s) sum += c[base + s * along];
        height[m + 1] = sum * h_along;
      }
      const double d1 = (height[2] - height[0]) / (2.0 * h_across);
      const double d2 = (height[2] - 2.0 * height[1] + height[0]) / (h_across * h_across);
      out = -d2 / std::pow(1.0 + d1 * d1, 1.5);
    });
  }
  PX_PETSC(DMGlobalToLocal(vof_.dm(), kappa_, INSERT_VALUES, kappa_local_));
}

void TwoPhaseStepper::add_surface_tension(double dt, const double* beta, double* out) {
  const int dim = layout_.dim();
  ReadArray c(vof_.fraction_local()), kappa(kappa_local_);
  const Strides cells(vof_.ghost_box()), owned(layout_.owned_faces()), faces(layout_.ghost_faces());
  const IndexBox& box = vof_.ghost_box();
  for (int d = 0; d < dim; ++d) {
    const Axis& ax = layout_.axis(d);
    const long cd = cells.step[d];
    for_each(layout_.momentum_faces(d), [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      const long right = cells.at(i, j, k), left = right - cd;
      const double jump = c[right] - c[left];
      if (jump == 0.0) return;
      // The face's curvature: its two cells' where they have one, else their neighbours' across.
      double sum = 0.0;
      int count = 0;
      for (long n : {left, right}) {
        if (std::isfinite(kappa[n])) sum += kappa[n], ++count;
      }
      if (count == 0) {
        for (int a = 0; a < dim; ++a) {
          if (a == d) continue;
          for (int s = -1; s <= 1; s += 2) {
            if (idx[a] + s < box.lo[a] || idx[a] + s >= box.hi[a]) continue;
            for (long n : {left + s * cells.step[a], right + s * cells.step[a]}) {
              if (std::isfinite(kappa[n])) sum += kappa[n], ++count;
            }
          }
        }
      }
      if (count == 0) return;
      const double force = *sigma_ * (sum / count) * jump / ax.spacing(idx[d]);
      out[owned.at(i, j, k) * dim + d] += dt * beta[faces.at(i, j, k) * dim + d] * force;
    });
  }
}

double TwoPhaseStepper::largest_viscous_diffusivity() const {
  if (!fluids_.viscous()) return 0.0;
  // The largest mu acting on a face's velocity (its two cells', its edges') over the face's
  // density.
  const int dim = layout_.dim();
  ReadArray c(vof_.fraction_local());
  const Strides cells(vof_.ghost_box());
  double worst = 0.0;
  for (int d = 0; d < dim; ++d) {
    const long cd = cells.step[d];
    for_each(layout_.momentum_faces(d), [&](int i, int j, int k) {
      const long cell = cells.at(i, j, k);
      double mu = std::max(fluids_.viscosity(c[cell]), fluids_.viscosity(c[cell - cd]));
      for (int a = 0; a < dim; ++a) {
        if (a == d) continue;
        const long ca = cells.step[a];
        mu = std::max({mu, edge_viscosity(fluids_, c.data(), cell, cd, ca),
                       edge_viscosity(fluids_, c.data(), cell + ca, cd, ca)});
      }
      worst = std::max(worst, mu / fluids_.density(0.5 * (c[cell] + c[cell - cd])));
    });
  }
  return max_all(worst);
}

double TwoPhaseStepper::stable_dt(double cfl) const {
  const int dim = layout_.dim();
  double inverse_h2 = 0.0, h_min = INFINITY;
  for (int a = 0; a < dim; ++a) {
    double h = INFINITY;
    for (int i = 0; i < layout_.axis(a).n(); ++i) h = std::min(h, layout_.axis(a).width(i));
    inverse_h2 += 1.0 / (h * h);
    h_min = std::min(h_min, h);
  }
  double dt = std::numeric_limits<double>::infinity();
  {
    ReadArray u(u_local_);
    const double vof = vof_.stable_dt(u.data());
    dt = std::min(vof, 2.0 * cfl * vof);  // the VOF's 1/2 is CFL 1 in the advective measure
  }
  const double nu = largest_viscous_diffusivity();
  if (nu > 0.0) dt = std::min(dt, 1.0 / (4.0 * nu * inverse_h2));
  if (scene_.gravity) {
    dt = std::min(dt, std::sqrt(h_min / (std::numbers::pi * scene_.gravity->norm())));
  }
  if (sigma_) {
    dt = std::min(dt, std::sqrt((fluids_.rho_l + fluids_.rho_g) * h_min * h_min * h_min /
                                (4.0 * std::numbers::pi * *sigma_)));
  }
  return dt;
}

double TwoPhaseStepper::max_velocity() const {
  ReadArray u(u_);
  double m = 0.0;
  PetscInt n = 0;
  PX_PETSC(VecGetLocalSize(u_, &n));
  for (PetscInt i = 0; i < n; ++i) m = std::max(m, std::abs(u[i]));
  return max_all(m);
}

double TwoPhaseStepper::kinetic_energy() const {
  const int dim = layout_.dim();
  ReadArray u(u_local_), c(vof_.fraction_local());
  const Strides faces(layout_.ghost_faces()), cells(vof_.ghost_box());
  double e = 0.0;
  for (int d = 0; d < dim; ++d) {
    for_each(layout_.domain_faces(d), [&](int i, int j, int k) {
      const long cell = cells.at(i, j, k);
      const double rho = fluids_.density(0.5 * (c[cell] + c[cell - cells.step[d]]));
      const double v = u[faces.at(i, j, k) * dim + d];
      e += 0.5 * rho * v * v * layout_.face_volume(d, i, j, k);
    });
  }
  return sum_all(e);
}

double TwoPhaseStepper::surface_mode(double wavelength) const {
  ReadArray c(vof_.fraction());
  const IndexBox& owned = layout_.owned_cells();
  const Strides at(owned);
  const double k = 2.0 * std::numbers::pi / wavelength, x0 = layout_.axis(0).lo();
  double sum = 0.0;
  for_each(owned, [&](int i, int j, int kk) {
    sum += c[at.at(i, j, kk)] * std::cos(k * (layout_.axis(0).centre(i) - x0)) *
           layout_.cell_volume(i, j, kk);
  });
  const double dx = layout_.axis(0).width(0), half = 0.5 * k * dx;
  double depth = 1.0;
  for (int a = 2; a < layout_.dim(); ++a) depth *= layout_.axis(a).hi() - layout_.axis(a).lo();
  const double length = layout_.axis(0).hi() - layout_.axis(0).lo();
  return 2.0 * sum_all(sum) / (length * depth) / (std::sin(half) / half);
}

void TwoPhaseStepper::save(Checkpoint& c) const {
  ReadArray u(u_), p(p_);
  PetscInt nu = 0, np = 0;
  PX_PETSC(VecGetLocalSize(u_, &nu));
  PX_PETSC(VecGetLocalSize(p_, &np));
  c.write("eulerian/velocity", std::span<const double>(u.data(), static_cast<std::size_t>(nu)),
          layout_.face_block(), layout_.dim());
  c.write("eulerian/pressure", std::span<const double>(p.data(), static_cast<std::size_t>(np)),
          layout_.cell_block());
  c.write("eulerian/time", t_);
  c.write("eulerian/previous_dt", previous_dt_);
  vof_.save(c);
  advection_.save(c);
  if (fluids_.viscous()) {
    c.write("eulerian/viscous_previous", std::span<const double>(viscous_before_),
            layout_.face_block(), layout_.dim());
  }
  c.write("eulerian/steps", stats_.steps);
}

void TwoPhaseStepper::load(const Checkpoint& c) {
  {
    WriteArray u(u_), p(p_);
    PetscInt nu = 0, np = 0;
    PX_PETSC(VecGetLocalSize(u_, &nu));
    PX_PETSC(VecGetLocalSize(p_, &np));
    c.read("eulerian/velocity", std::span<double>(u.data(), static_cast<std::size_t>(nu)),
           layout_.face_block(), layout_.dim());
    c.read("eulerian/pressure", std::span<double>(p.data(), static_cast<std::size_t>(np)),
           layout_.cell_block());
  }
  t_ = c.number("eulerian/time");
  previous_dt_ = c.number("eulerian/previous_dt");
  vof_.load(c);
  advection_.load(c);
  if (fluids_.viscous()) {
    c.read("eulerian/viscous_previous", std::span<double>(viscous_before_), layout_.face_block(),
           layout_.dim());
  }
  stats_ = TwoPhaseStatistics{};
  stats_.steps = c.integer("eulerian/steps");
  refresh(t_);
}

}  // namespace parallax::eulerian
