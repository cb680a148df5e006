#pragma once
// The label solver's class (see lagrangian_solver.h for the method); its set-up and stepping are in
// label_solver_run.cpp, its scene-facing description (options, terms, bounds) in label_solver.cpp.
#include <cmath>
#include <memory>

#include "lagrangian/label_flow.h"
#include "lagrangian/label_output.h"
#include "lagrangian/monitors.h"
#include "lagrangian/prescribed_line.h"
#include "lagrangian/rattle.h"
#include "lagrangian/sampling.h"

namespace parallax::lagrangian {

// Label elements per axis of a level: its `cells`, or the box lengths over its `spacing`.
std::array<int, 2> element_counts(const Scene& scene, const Resolution& level);
// The solver's options for a scene: its block or the defaults.
Options scene_options(const Scene& scene, const OptionSchema& schema);
// kappa = C rho U (U + c) of the hourglass control (hourglass_control.cpp): the scale of the
// dynamic pressure (Gerstner: rho U c = rho g A, c = sqrt(g lambda / 2 pi); Taylor–Green: rho U^2).
double hourglass_stiffness(const Scene& scene, const Options& o);

class LabelSolver : public Solver {
 public:
  std::string_view name() const override { return "lagrangian"; }

  OptionSchema options() const override;
  Support supports(const Scene& scene) const override;
  bool distributed(const Scene&) const override { return true; }
  std::vector<Term> terms(const Scene& scene) const override;
  std::vector<StabilityBound> bounds(const Scene& scene, const Resolution& level) const override;

  void start(const Scene& scene, const Resolution& level) override;
  double time() const override { return state_.t; }
  // The scene's bounds (computed at start) over sqrt(cond(dX/da)): a cell of condition number c has
  // a smallest physical width of about h / sqrt(c).
  double stable_dt() const override {
    return static_dt_ / std::sqrt(std::max(1.0, monitors_->last().distortion));
  }
  void advance(double dt) override;
  Diagnostics diagnostics() const override { return monitors_->diagnostics(*dynamics_); }

  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override {
    sampler_->velocity(state_, points, out);
  }

  std::optional<double> surface_elevation(double x) const override {
    if (!flow_->free_surface()) return std::nullopt;
    return sampler_->surface_elevation(state_, x);
  }

  ResolutionInfo resolution() const override {
    ResolutionInfo r;
    r.cells = {grid_->elements_a(), grid_->elements_b()};
    r.unknowns = grid_->node_count();
    r.h = grid_->element_width();
    r.unit = "label";
    return r;
  }

  Metrics metrics() const override;
  void write(Output& out) const override { write_labels(out, *grid_, *flow_, state_, rho_g_); }
  void save(Checkpoint& c) const override;
  void load(const Checkpoint& c) override;

 private:
  void build(const Scene& scene, const Options& o);
  std::vector<Term> built_terms() const;
  void check_distortion(double previous, double dt);

  const Scene* scene_ = nullptr;
  std::unique_ptr<LabelFlow> flow_;
  std::unique_ptr<LabelGrid> grid_;
  VecHandle mass_, inverse_mass_, free_;
  std::unique_ptr<Rattle> dynamics_;
  std::unique_ptr<Monitors> monitors_;
  std::unique_ptr<Sampler> sampler_;
  LabelState state_;
  Vec rho_g_ = Vec::Zero();
  double static_dt_ = 0.0, distortion_limit_ = 50.0;
  double distortion_time_ = NAN;
  long steps_ = 0;
};

}  // namespace parallax::lagrangian
