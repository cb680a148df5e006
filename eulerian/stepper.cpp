#include "eulerian/stepper.h"

#include <fmt/format.h>

#include <cmath>

#include "core/analytic/exact_flow.h"
#include "core/analytic/random_vortices.h"
#include "core/analytic/shear_layer.h"
#include "core/analytic/taylor_green.h"
#include "core/nan_max.h"
#include "core/parallel.h"
#include "core/scales.h"
#include "eulerian/projection.h"

namespace parallax::eulerian {

namespace {

std::unique_ptr<PoissonSolver> make_poisson(const Layout& layout, const BoundaryConditions& bc,
                                            PoissonMethod method, const CutFluxes* cut) {
  if (cut) return make_krylov_poisson(layout, bc, cut->poisson_matrix());
  if (method == PoissonMethod::fft) return make_fft_poisson(layout);
  return make_krylov_poisson(layout, bc, method);
}

std::optional<CutFluxes> make_cut_fluxes(const Scene& scene, const Layout& layout,
                                         const BoundaryConditions& bc, const Settings& settings) {
  if (scene.bodies.empty() || !settings.cut_cells) return std::nullopt;
  return std::make_optional<CutFluxes>(scene.bodies, layout, bc, settings.cut_cell_merge);
}

std::string vector_text(const Vec& v, int dim) {
  return fmt::format("({})", fmt::join(v.data(), v.data() + dim, ", "));
}

std::optional<UniformForce> uniform_force(const Scene& scene) {
  if (!scene.gravity && !scene.body_force) return std::nullopt;
  UniformForce f;
  const int dim = scene.domain.dim;
  if (scene.gravity) {
    f.acceleration += *scene.gravity;
    f.parts.push_back({"gravity", fmt::format("g = {} m/s^2", vector_text(*scene.gravity, dim))});
  }
  if (scene.body_force) {
    f.acceleration += *scene.body_force;
    f.parts.push_back(
        {"body force", fmt::format("a = {} m/s^2", vector_text(*scene.body_force, dim))});
  }
  return f;
}

}  // namespace

Stepper::Stepper(const Scene& scene, const Layout& layout, const BoundaryConditions& bc,
                 const Settings& settings)
    : scene_(scene),
      layout_(layout),
      bc_(bc),
      settings_(settings),
      advection_(layout),
      cut_(make_cut_fluxes(scene, layout, bc, settings)),
      force_(uniform_force(scene)),
      poisson_(make_poisson(layout, bc, settings.poisson, cut_ ? &*cut_ : nullptr)),
      velocity_scale_(velocity_scale(scene)) {
  if (!scene.bodies.empty()) immersed_.emplace(scene.bodies, layout);
  if (scene.fluid.viscous()) {
    viscous_.emplace(layout, bc, *scene.fluid.viscosity, settings.viscous_tolerance,
                     immersed_ ? &*immersed_ : nullptr);
  }
  PX_PETSC(DMCreateGlobalVector(layout.face_dm(), u_.out()));
  PX_PETSC(DMCreateLocalVector(layout.face_dm(), u_local_.out()));
  PX_PETSC(VecZeroEntries(u_local_));
  work_local_ = duplicate(u_local_);
  if (cut_) {
    transport_ = duplicate(u_);
    transport_local_ = duplicate(u_local_);
  }
  tendency_ = duplicate(u_);
  PX_PETSC(DMCreateGlobalVector(layout.cell_dm(), p_.out()));
  PX_PETSC(DMCreateLocalVector(layout.cell_dm(), p_local_.out()));
  PX_PETSC(VecZeroEntries(p_local_));
  phi_ = duplicate(p_);
  phi_local_ = duplicate(p_local_);
  rhs_ = duplicate(p_);
  div_ = duplicate(p_);
  phi_guess_.emplace(phi_, "eulerian/pressure_guess");
  // max over cells of sum_a 1 / w_a
  double inverse = 0.0;
  for_each(layout.owned_cells(), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    double sum = 0.0;
    for (int a = 0; a < layout.dim(); ++a) sum += 1.0 / layout.axis(a).width(idx[a]);
    inverse = std::max(inverse, sum);
  });
  rate_floor_ = velocity_scale_ * max_all(inverse);
}

std::vector<Term> Stepper::terms() const {
  std::vector<Term> t = {
      {"convection", advection_.describe()},
      {"pressure projection",
       fmt::format("incremental, {} update; Poisson by {}{}, max h|div u|/U <= {:g}",
                   rotational() ? "rotational" : "standard", poisson_->describe(),
                   cut_ ? " on the cut-cell operator" : "", settings_.divergence_tolerance)}};
  if (viscous_) t.push_back({"viscous diffusion", viscous_->describe()});
  if (force_) t.insert(t.end(), force_->parts.begin(), force_->parts.end());
  if (immersed_) {
    t.push_back({"immersed bodies",
                 fmt::format("{}; {}", immersed_->describe(),
                             cut_ ? cut_->describe() : std::string("staircase fluxes"))});
  }
  return t;
}

void Stepper::refresh(double t) {
  PX_PETSC(DMGlobalToLocal(layout_.face_dm(), u_, INSERT_VALUES, u_local_));
  WriteArray u(u_local_);
  bc_.fill(u.data(), t);
}

void Stepper::initialise() {
  t_ = 0.0;
  const auto flow = make_exact_flow(scene_);
  const bool moving =
      flow && (scene_.initial_as<TaylorGreenState>() || scene_.initial_as<GerstnerState>() ||
               scene_.initial_as<PoiseuilleState>());
  {
    WriteArray u(u_);
    const Strides owned(layout_.owned_faces());
    const int dim = layout_.dim();
    if (scene_.initial_as<TurbulenceState>()) {
      // Fluxes from the stream function at the cells' corners: u = (psi_top - psi_bottom) / dy on
      // an x-face, v = -(psi_right - psi_left) / dx on a y-face, so that the sum over a cell's
      // faces cancels corner by corner (D u = 0 to round-off, before any projection).
      const RandomVortices field = RandomVortices::from_scene(scene_);
      const CartesianGrid& grid = layout_.grid();
      for_each(layout_.owned_faces(), [&](int i, int j, int k) {
        for (int d = 0; d < dim; ++d) {
          const int across = 1 - d;
          const int n = across == 0 ? i : j;
          if (n >= grid.cells(across)) continue;  // a face past the last cell is a ghost
          const double w = grid.width(across, n);
          Vec lo = layout_.face_point(d, i, j, k), hi = lo;
          lo[across] -= 0.5 * w, hi[across] += 0.5 * w;
          const double sign = d == 0 ? 1.0 : -1.0;
          u[owned.at(i, j, k) * dim + d] =
              sign * (field.stream_function(hi) - field.stream_function(lo)) / w;
        }
      });
    } else if (const auto* tg = scene_.initial_as<TaylorGreen3DState>()) {
      // Point values on the faces: the MAC divergence of sin kx cos ky cos kz e_x - cos kx sin ky
      // cos kz e_y cancels exactly (both differences carry the factor 2 sin(kh/2)/h).
      for_each(layout_.owned_faces(), [&](int i, int j, int k) {
        for (int d = 0; d < dim; ++d) {
          u[owned.at(i, j, k) * dim + d] =
              taylor_green_3d_velocity(*tg, scene_.domain, layout_.face_point(d, i, j, k))[d];
        }
      });
    } else if (const auto* layer = scene_.initial_as<ShearLayerState>()) {
      // u(y) and v(x): divergence-free on the faces as it is point by point.
      for_each(layout_.owned_faces(), [&](int i, int j, int k) {
        for (int d = 0; d < dim; ++d) {
          u[owned.at(i, j, k) * dim + d] =
              shear_layer_velocity(*layer, scene_.domain, layout_.face_point(d, i, j, k))[d];
        }
      });
    } else {
      for_each(layout_.owned_faces(), [&](int i, int j, int k) {
        for (int d = 0; d < dim; ++d) {
          u[owned.at(i, j, k) * dim + d] =
              moving ? flow->velocity(layout_.face_point(d, i, j, k), 0.0)[d] : 0.0;
        }
      });
    }
  }
  PX_PETSC(VecZeroEntries(p_));
  PX_PETSC(VecZeroEntries(phi_));
  refresh(0.0);
  {
    WriteArray u(u_local_);
    bc_.extrapolate_outflow(u.data());
  }
  // Project the sampled field: D u = 0 from the start (the increment is then discarded).
  solve_pressure(1.0, 1.0);
  correct_velocity(1.0);
  PX_PETSC(VecZeroEntries(phi_));
  refresh(0.0);
  stats_ = StepStatistics{};
  measure();
}

void Stepper::explicit_tendency(double dt) {
  PX_PETSC(VecZeroEntries(tendency_));
  if (cut_) {
    // The pressure gradient the projection applies, and the velocity that carries the cut
    // faces' fluxes in the convection.
    cut_->add_gradient(p_, -dt, tendency_);
    PX_PETSC(VecCopy(u_, transport_));
    {
      ReadArray u(u_local_);
      WriteArray w(transport_);
      cut_->transport_velocity(u.data(), w.data());
    }
    PX_PETSC(DMGlobalToLocal(layout_.face_dm(), transport_, INSERT_VALUES, transport_local_));
    WriteArray w(transport_local_);
    bc_.fill(w.data(), t_);
  }
  WriteArray r(tendency_);
  {
    ReadArray u(u_local_), p(p_local_);
    if (cut_) {
      ReadArray w(transport_local_);
      advection_.add_explicit(u.data(), dt, r.data(), w.data());
    } else {
      advection_.add_explicit(u.data(), dt, r.data());
      add_gradient(layout_, p.data(), -dt, r.data());
    }
    if (viscous_) viscous_->add_laplacian(u.data(), 0.5 * dt, r.data());
  }
  if (force_) {
    const int dim = layout_.dim();
    const Strides owned(layout_.owned_faces());
    for (int d = 0; d < dim; ++d) {
      const double f = dt * force_->acceleration[d];
      if (f == 0.0) continue;
      for_each(layout_.momentum_faces(d),
               [&](int i, int j, int k) { r[owned.at(i, j, k) * dim + d] += f; });
    }
  }
  if (!viscous_) return;
  // The implicit half of Crank–Nicolson sees the boundary values of t + dt.
  if (!bc_.unsteady()) {
    ReadArray u(u_local_);
    viscous_->add_laplacian(u.data(), 0.5 * dt, r.data());
    return;
  }
  PX_PETSC(VecCopy(u_local_, work_local_));
  WriteArray w(work_local_);
  bc_.fill(w.data(), t_ + dt);
  viscous_->add_laplacian(w.data(), 0.5 * dt, r.data());
}

void Stepper::predict_velocity(double dt) {
  if (immersed_) {
    // The solid faces return to the body's velocity (zero): the increment is -u^n there.
    ReadArray u(u_);
    WriteArray r(tendency_);
    for (long e : immersed_->solid_entries()) r[e] = -u[e];
  }
  if (viscous_) stats_.viscous_iterations = viscous_->solve(tendency_, dt);
  PX_PETSC(VecAXPY(u_, 1.0, tendency_));
  refresh(t_ + dt);
  WriteArray u(u_local_);
  bc_.extrapolate_outflow(u.data());
}

// M phi = -V D u* / dt until max h |D u| / U <= divergence_tolerance after the correction;
// `scale` = dt (1 for the initial projection).
int Stepper::solve_pressure(double dt, double scale) {
  {
    ReadArray u(u_local_);
    WriteArray div(div_);
    divergence_of(u.data(), div.data());
  }
  {
    ReadArray div(div_);
    WriteArray b(rhs_);
    const Strides at(layout_.owned_cells());
    for_each(layout_.owned_cells(), [&](int i, int j, int k) {
      const long c = at.at(i, j, k);
      b[c] = -layout_.cell_volume(i, j, k) * div[c] / scale;
    });
  }
  // The divergence is measured against the speed of u*, which the projection changes little.
  const int its = poisson_->solve(
      rhs_, phi_, settings_.divergence_tolerance * reference_speed(max_speed(u_local_)) / dt);
  if (cut_) cut_->share_merged(phi_);
  PX_PETSC(DMGlobalToLocal(layout_.cell_dm(), phi_, INSERT_VALUES, phi_local_));
  return its;
}

void Stepper::divergence_of(const double* u, double* div) const {
  divergence(layout_, u, div);
  if (cut_) cut_->add_divergence(u, div);
}

void Stepper::correct_velocity(double dt) {
  if (cut_) {
    {
      ReadArray u(u_local_);
      WriteArray out(u_);
      copy_owned_faces(layout_, u.data(), out.data());
    }
    cut_->correct(phi_, dt, u_);
    return;
  }
  {
    ReadArray u(u_local_), phi(phi_local_);
    WriteArray out(u_);
    eulerian::correct_velocity(layout_, bc_, u.data(), phi.data(), dt, out.data());
  }
}

void Stepper::update_pressure() {
  PX_PETSC(VecAXPY(p_, 1.0, phi_));
  if (rotational()) PX_PETSC(VecAXPY(p_, -0.5 * viscous_->viscosity(), div_));
  PX_PETSC(DMGlobalToLocal(layout_.cell_dm(), p_, INSERT_VALUES, p_local_));
}

namespace {

// PETSc log stages, so that -log_view shows where a step's time goes.
struct Stages {
  PetscLogStage tendency, predict, pressure, correct;
  Stages() {
    PetscLogStageRegister("eulerian tendency", &tendency);
    PetscLogStageRegister("eulerian predict", &predict);
    PetscLogStageRegister("eulerian pressure", &pressure);
    PetscLogStageRegister("eulerian correct", &correct);
  }
};

const Stages& stages() {
  static const Stages s;
  return s;
}

}  // namespace

void Stepper::advance(double dt) {
  const Stages& stage = stages();
  PetscLogStagePush(stage.tendency);
  explicit_tendency(dt);
  PetscLogStagePop();
  PetscLogStagePush(stage.predict);
  predict_velocity(dt);
  PetscLogStagePop();
  PetscLogStagePush(stage.pressure);
  phi_guess_->predict(phi_, dt);
  const int its = solve_pressure(dt, dt);
  PetscLogStagePop();
  PetscLogStagePush(stage.correct);
  correct_velocity(dt);
  update_pressure();
  t_ += dt;
  last_dt_ = dt;
  refresh(t_);
  measure();
  PetscLogStagePop();
  stats_.poisson_iterations = its;
  stats_.poisson_iterations_sum += its;
  stats_.poisson_iterations_max = std::max(stats_.poisson_iterations_max, its);
  ++stats_.steps;
}

// max |u_d| over the faces of the domain.
double Stepper::max_speed(PetscVec u_local) const {
  const int dim = layout_.dim();
  const Strides faces(layout_.ghost_faces());
  ReadArray u(u_local);
  double umax = 0.0;
  for (int d = 0; d < dim; ++d) {
    for_each(layout_.domain_faces(d), [&](int i, int j, int k) {
      umax = std::max(umax, std::abs(u[faces.at(i, j, k) * dim + d]));
    });
  }
  return max_all(umax);
}

// The speed the divergence is measured against: the state's, or the scene's for a fluid at rest.
double Stepper::reference_speed(double speed) const {
  return speed > 0.0 ? speed : velocity_scale_;
}

void Stepper::measure() {
  const int dim = layout_.dim();
  const Strides faces(layout_.ghost_faces());
  const double umax = max_speed(u_local_);
  ReadArray u(u_local_);
  // The divergence the projection controls (cut faces included) into div_, free again once
  // update_pressure has used D u*.
  WriteArray div(div_);
  divergence_of(u.data(), div.data());
  const Strides cells(layout_.owned_cells());
  double rate = 0.0, worst = 0.0;
  for_each(layout_.owned_cells(), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const long f = faces.at(i, j, k) * dim;
    double sum = 0.0, h = INFINITY;
    for (int a = 0; a < dim; ++a) {
      const double w = layout_.axis(a).width(idx[a]);
      sum += std::max(std::abs(u[f + a]), std::abs(u[f + faces.step[a] * dim + a])) / w;
      h = std::min(h, w);
    }
    rate = std::max(rate, sum);
    worst = std::max(worst, std::abs(div[cells.at(i, j, k)]) * h);
  });
  u_max_ = umax;
  rate_ = std::max(max_all(rate), rate_floor_);
  stats_.divergence = max_all(worst) / reference_speed(u_max_);

  stats_.divergence_max = max_or_nan(stats_.divergence_max, stats_.divergence);
}

void Stepper::save(Checkpoint& c) const {
  const auto faces = layout_.face_block();
  const auto cells = layout_.cell_block();
  const int dim = layout_.dim();
  {
    ReadArray u(u_);
    c.write("eulerian/velocity", std::span<const double>(u.data(), faces.local_size() * dim), faces,
            dim);
  }
  {
    ReadArray p(p_), phi(phi_);
    c.write("eulerian/pressure", std::span<const double>(p.data(), cells.local_size()), cells);
    c.write("eulerian/pressure_increment", std::span<const double>(phi.data(), cells.local_size()),
            cells);
  }
  c.write("eulerian/time", t_);
  c.write("eulerian/last_dt", last_dt_);
  c.write("eulerian/steps", stats_.steps);
  c.write("eulerian/poisson_iterations_sum", stats_.poisson_iterations_sum);
  c.write("eulerian/poisson_iterations_max", static_cast<long>(stats_.poisson_iterations_max));
  c.write("eulerian/poisson_iterations_last", static_cast<long>(stats_.poisson_iterations));
  c.write("eulerian/divergence_max", stats_.divergence_max);
  advection_.save(c);
  phi_guess_->save(c, cells, 1);
  if (viscous_) viscous_->save(c);
}

void Stepper::load(const Checkpoint& c) {
  const auto faces = layout_.face_block();
  const auto cells = layout_.cell_block();
  const int dim = layout_.dim();
  {
    WriteArray u(u_);
    c.read("eulerian/velocity", std::span<double>(u.data(), faces.local_size() * dim), faces, dim);
  }
  {
    WriteArray p(p_), phi(phi_);
    c.read("eulerian/pressure", std::span<double>(p.data(), cells.local_size()), cells);
    c.read("eulerian/pressure_increment", std::span<double>(phi.data(), cells.local_size()), cells);
  }
  t_ = c.number("eulerian/time");
  last_dt_ = c.number("eulerian/last_dt");
  stats_.steps = c.integer("eulerian/steps");
  stats_.poisson_iterations_sum = c.integer("eulerian/poisson_iterations_sum");
  stats_.poisson_iterations_max = static_cast<int>(c.integer("eulerian/poisson_iterations_max"));
  stats_.poisson_iterations = static_cast<int>(c.integer("eulerian/poisson_iterations_last"));
  const double divergence_max = c.number("eulerian/divergence_max");
  advection_.load(c);
  phi_guess_->load(c, cells, 1);
  if (viscous_) viscous_->load(c);
  PX_PETSC(DMGlobalToLocal(layout_.cell_dm(), p_, INSERT_VALUES, p_local_));
  PX_PETSC(DMGlobalToLocal(layout_.cell_dm(), phi_, INSERT_VALUES, phi_local_));
  refresh(t_);
  measure();
  stats_.divergence_max = divergence_max;
}

}  // namespace parallax::eulerian
