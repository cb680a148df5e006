#include "lagrangian/rattle.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace parallax::lagrangian {

Rattle::Rattle(const LabelGrid& grid, std::unique_ptr<Constraint> constraint,
               std::unique_ptr<PressureSolver> solver, ::Vec inverse_mass,
               std::vector<std::unique_ptr<KickTerm>> kicks,
               std::vector<std::unique_ptr<SplitTerm>> splits, std::unique_ptr<PrescribedLine> line,
               RattleOptions options)
    : grid_(grid),
      constraint_(std::move(constraint)),
      solver_(std::move(solver)),
      w_(inverse_mass),
      kicks_(std::move(kicks)),
      splits_(std::move(splits)),
      line_(std::move(line)),
      options_(options) {
  d_local_ = local_vector(grid.nodes());
  v_local_ = local_vector(grid.nodes());
  force_ = global_vector(grid.nodes());
  corr_ = global_vector(grid.nodes());
  lambda_ = global_vector(grid.vertices());
  residual_ = global_vector(grid.vertices());
  delta_ = global_vector(grid.vertices());
  multiplier_ = global_vector(grid.vertices());
}

double Rattle::potential_energy(const LabelState& s) const {
  double e = 0.0;
  for (const auto& k : kicks_) e += k->potential_energy(s);
  return e;
}

void Rattle::linearise(::Vec d) {
  to_local(grid_.nodes(), d, d_local_);
  constraint_->linearise(d_local_);
  constraint_->assemble(d_local_, w_, solver_->matrix());
  solver_->refresh();
}

void Rattle::project(::Vec v) {
  to_local(grid_.nodes(), v, v_local_);
  constraint_->apply(v_local_, residual_);
  LAG_PETSC(VecScale(residual_, -1.0));
  solver_->solve(residual_, multiplier_);
  constraint_->apply_transpose(multiplier_, force_);
  LAG_PETSC(VecPointwiseMult(force_, force_, w_));
  LAG_PETSC(VecAXPY(v, 1.0, force_));
}

void Rattle::kick(LabelState& s, double dt) {
  for (const auto& k : kicks_) k->add_acceleration(s, s.v, dt);
}

void Rattle::shake(LabelState& s) {
  constraint_->apply_transpose(lambda_, force_);
  LAG_PETSC(VecPointwiseMult(corr_, force_, w_));
  LAG_PETSC(VecAXPY(s.d, 1.0, corr_));
  for (iterations_ = 0;; ++iterations_) {
    to_local(grid_.nodes(), s.d, d_local_);
    violation_ = constraint_->residual(d_local_, residual_);
    if (violation_ <= options_.tolerance) break;
    if (iterations_ == options_.max_iterations) {
      throw SolverFailure(
          fmt::format("SHAKE did not reach the constraint tolerance {:.3g} in {} "
                      "iterations (violation {:.3g}): the step is too large for the "
                      "label grid's deformation",
                      options_.tolerance, iterations_, violation_));
    }
    solver_->solve(residual_, delta_);
    LAG_PETSC(VecAXPY(lambda_, -1.0, delta_));
    constraint_->apply_transpose(delta_, force_);
    LAG_PETSC(VecPointwiseMult(force_, force_, w_));
    LAG_PETSC(VecAXPY(s.d, -1.0, force_));
    LAG_PETSC(VecAXPY(corr_, -1.0, force_));
  }
  total_iterations_ += iterations_;
}

void Rattle::start(LabelState& s) {
  if (line_) line_->set(s.d, s.v, s.t);
  linearise(s.d);
  LAG_PETSC(VecSet(lambda_, 0.0));
  shake(s);
  linearise(s.d);
  project(s.v);
  // S p = -G a - 2 Q(v): the pressure that keeps C'' = 0 (a: the kicks' and the line's
  // accelerations).
  LAG_PETSC(VecSet(force_, 0.0));
  for (const auto& k : kicks_) k->add_acceleration(s, force_, 1.0);
  if (line_) line_->set_acceleration(force_, s.t);
  to_local(grid_.nodes(), force_, v_local_);
  constraint_->apply(v_local_, residual_);
  to_local(grid_.nodes(), s.v, v_local_);
  constraint_->quadratic(v_local_, delta_);
  LAG_PETSC(VecAXPY(residual_, 2.0, delta_));
  LAG_PETSC(VecScale(residual_, -1.0));
  solver_->solve(residual_, s.p);
}

void Rattle::step(LabelState& s, double h) {
  const VelocityProjection projection = [this](::Vec v) { project(v); };
  for (const auto& t : splits_) t->advance(s, 0.5 * h, projection);
  kick(s, 0.5 * h);
  LAG_PETSC(VecAXPY(s.d, h, s.v));
  if (line_) line_->set(s.d, s.v, s.t + h);
  LAG_PETSC(VecCopy(s.p, lambda_));
  LAG_PETSC(VecScale(lambda_, 0.5 * h * h));
  shake(s);
  LAG_PETSC(VecAXPY(s.v, 1.0 / h, corr_));
  kick(s, 0.5 * h);
  if (line_) line_->set(s.d, s.v, s.t + h);
  linearise(s.d);
  project(s.v);
  LAG_PETSC(VecAXPBY(s.p, 2.0 / h, 0.0, multiplier_));
  for (const auto& t : splits_) t->advance(s, 0.5 * h, projection);
  s.t += h;
}

std::vector<Term> Rattle::terms() const {
  std::vector<Term> t = {
      {"label dynamics", "RATTLE (constrained Störmer–Verlet), Q2 positions, lumped GLL mass"},
      {"incompressibility J = J0",
       "continuous Q1 pressure multipliers (Taylor–Hood), S solved by " + solver_->describe()}};
  for (const auto& k : kicks_) t.push_back(k->describe());
  for (const auto& s : splits_) t.push_back(s->describe());
  if (line_) t.push_back({"bottom label line", "moves on the exact Gerstner orbits"});
  return t;
}

}  // namespace parallax::lagrangian
