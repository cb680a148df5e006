#include "lagrangian/label_solver.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/scales.h"
#include "lagrangian/lagrangian_solver.h"

namespace parallax::lagrangian {

std::array<int, 2> element_counts(const Scene& scene, const Resolution& level) {
  const auto n = scene.cells(level, 2);
  return {n[0], n[1]};
}

Options scene_options(const Scene& scene, const OptionSchema& schema) {
  if (const SolverBlock* block = scene.solver("lagrangian")) return block->options;
  return default_options(schema);
}

OptionSchema LabelSolver::options() const {
  return {
      {"distortion_limit",
       OptionKind::number,
       50.0,
       "the run stops (status unstable) when max cond(dX/da) over the label grid passes this",
       {},
       1.0,
       {}},
      {"constraint_tolerance",
       OptionKind::number,
       1e-12,
       "SHAKE tolerance on the constraint violation (projection of J - J0 per element)",
       {},
       1e-15,
       1e-3},
      {"max_iterations",
       OptionKind::integer,
       50L,
       "SHAKE or implicit-midpoint iterations per step before giving up",
       {},
       1.0,
       1000.0},
      {"pressure_solver",
       OptionKind::choice,
       std::string("direct"),
       "direct: MUMPS LU of G W G^T per step; cg: CG + GAMG",
       {"direct", "cg"},
       {},
       {}},
      {"hourglass_stiffness",
       OptionKind::number,
       5.0,
       "C in kappa = C rho U (U + c), the stiffness on the pointwise volume error (0: none)",
       {},
       0.0,
       1e6},
      {"depth_grading",
       OptionKind::number,
       1.0,
       "label element height at the bottom over that at the surface (geometric; waves only)",
       {},
       1.0,
       1000.0},
  };
}

Support LabelSolver::supports(const Scene& scene) const {
  std::string why;
  if (!make_label_flow(scene, &why)) return Support::no(why);
  return Support::yes();
}

// Read from the built dynamics (rattle.h, terms.h): this solver's when started on the scene, else
// those built for the scene's first level.
std::vector<Term> LabelSolver::terms(const Scene& scene) const {
  if (dynamics_ && scene_ == &scene) return built_terms();
  LabelSolver probe;
  probe.start(scene, scene.level("lagrangian", 0));
  return probe.built_terms();
}

std::vector<Term> LabelSolver::built_terms() const {
  std::vector<Term> t = dynamics_->terms();
  if (flow_->free_surface()) {
    t.push_back({"free surface", "p = p_atm on the label line b = 0 (natural condition)"});
  }
  return t;
}

std::vector<StabilityBound> LabelSolver::bounds(const Scene& scene, const Resolution& level) const {
  std::string why;
  const auto flow = make_label_flow(scene, &why);
  if (!flow) return {};
  const auto [na, nb] = element_counts(scene, level);
  const LabelGridSpec g =
      flow->grid(na, nb, scene_options(scene, options()).number("depth_grading"));
  double hb = INFINITY;
  for (int k = 0; k < nb; ++k) hb = std::min(hb, g.b_edges[k + 1] - g.b_edges[k]);
  const double ha = g.length_a / na, dmin = 0.5 * std::min(ha, hb);
  std::vector<StabilityBound> b;
  b.push_back({"label displacement", dmin / velocity_scale(scene), "h_node / U"});
  if (scene.gravity && scene.initial_as<GerstnerState>()) {
    const double omega = std::sqrt(scene.gravity->norm() * 2.0 * std::numbers::pi / ha);
    b.push_back({"surface gravity wave (Verlet)", 2.0 / omega, "2 / sqrt(g 2 pi / h_a)"});
  }
  if (scene.fluid.viscous()) {
    const double h = std::min(ha, hb);
    b.push_back(
        {"viscous (explicit Heun)", h * h / (12.0 * *scene.fluid.viscosity), "h^2 / (12 nu)"});
  }
  const double kappa = hourglass_stiffness(scene, scene_options(scene, options()));
  if (kappa > 0) {
    // The stiffest hourglass-control mode: wave speed sqrt(kappa / rho), wavenumber pi / h_node.
    // The lightest nodes carry rho J0: J0 is smallest at one end of the label rectangle.
    const double j0 = std::min(flow->j0(g.b_edges.front()), flow->j0(g.b_edges.back()));
    const double omega = std::sqrt(kappa / (scene.fluid.density * j0)) * std::numbers::pi / dmin;
    b.push_back(
        {"hourglass stiffness (Verlet)", 2.0 / omega, "2 h_node / (pi sqrt(kappa / rho J0))"});
  }
  return b;
}

}  // namespace parallax::lagrangian
