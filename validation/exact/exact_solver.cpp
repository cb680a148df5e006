#include "validation/exact/exact_solver.h"

#include <fmt/format.h>

#include <cmath>

#include "core/analytic/gerstner.h"
#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/grid.h"
#include "core/output.h"
#include "core/parallel.h"
#include "validation/exact/exact_fields.h"

namespace parallax {

namespace {

class ExactSolver : public Solver {
 public:
  std::string_view name() const override { return "exact"; }

  Support supports(const Scene& scene) const override {
    // The closed forms are of the scene's flow without bodies or forcing, in the plane.
    if (!scene.bodies.empty())
      return Support::no("the closed-form solutions have no immersed bodies");
    if (scene.body_force && !scene.initial_as<PoiseuilleState>())
      return Support::no(
          "only the Poiseuille start-up is a closed form with a body force (other than gravity)");
    if (scene.domain.dim != 2) return Support::no("the closed-form solutions here are 2D");
    if (make_exact_flow(scene)) return Support::yes();
    return Support::no(fmt::format("the initial state '{}' has no closed-form solution",
                                   initial_name(scene.initial)));
  }

  // The solution the solver evaluates, described by itself.
  std::vector<Term> terms(const Scene& scene) const override {
    if (flow_ && scene_ == &scene) return {{"closed-form solution", flow_->describe()}};
    const auto flow = make_exact_flow(scene);
    if (!flow) return {};
    return {{"closed-form solution", flow->describe()}};
  }

  std::vector<StabilityBound> bounds(const Scene&, const Resolution&) const override { return {}; }

  void start(const Scene& scene, const Resolution& level) override {
    const Support s = supports(scene);
    if (!s.ok)
      throw InputError(fmt::format("{}: the exact solver cannot run it: {}", scene.file, s.reason));
    scene_ = &scene;
    flow_ = make_exact_flow(scene);
    sampler_ = ExactFields(scene, level);
    t_ = 0.0;
  }

  double time() const override { return t_; }
  // Nothing to integrate: the step only sets how often monitors sample the closed form.
  double stable_dt() const override {
    return scene_->monitor.interval.value_or(scene_->time.end / 1000.0);
  }
  void advance(double dt) override { t_ += dt; }

  Diagnostics diagnostics() const override { return sampler_.diagnostics(*flow_, t_); }

  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override {
    for (std::size_t i = 0; i < points.size(); ++i) {
      out[i] = flow_->in_fluid(points[i], t_) ? flow_->velocity(points[i], t_) : Vec::Constant(NAN);
    }
  }

  std::optional<double> surface_elevation(double x) const override {
    if (const auto* g = dynamic_cast<const Gerstner*>(flow_.get()))
      return g->surface_elevation(x, t_);
    if (const auto* h = scene_->initial_as<HydrostaticState>())
      return scene_->domain.lo[1] + h->depth;
    return std::nullopt;
  }

  ResolutionInfo resolution() const override { return sampler_.resolution(); }

  Metrics metrics() const override {
    const Diagnostics d = diagnostics();
    Metrics m{{"kinetic_energy", d.kinetic_energy}};
    for (const auto& [k, v] : d.values) {
      if (k == "max_velocity") m[k] = v;
    }
    return m;
  }

  void write(Output& out) const override { sampler_.write(out, *flow_, t_); }
  void save(Checkpoint& c) const override { c.write("exact/time", t_); }
  void load(const Checkpoint& c) override { t_ = c.number("exact/time"); }

 private:
  const Scene* scene_ = nullptr;
  std::unique_ptr<ExactFlow> flow_;
  ExactFields sampler_;
  double t_ = 0.0;
};

}  // namespace

std::unique_ptr<Solver> make_exact_solver() {
  return std::make_unique<ExactSolver>();
}

}  // namespace parallax
