#include "eulerian/solver.h"

#include <fmt/format.h>

#include <cmath>

#include "core/analytic/gerstner.h"
#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/force_series.h"
#include "core/output.h"
#include "core/scales.h"
#include "eulerian/diagnostics.h"
#include "eulerian/fields.h"
#include "eulerian/forces.h"
#include "eulerian/settings.h"
#include "eulerian/stepper.h"
#include "eulerian/von_neumann.h"

namespace parallax::eulerian {

namespace {

// Above this Courant number the Adams–Bashforth 2 convection is not held by viscous damping.
constexpr double max_courant = 1.0;

// With bodies and a level's spacing h: cells of size h in the refined block, growing away from it
// (core/grid.h), the counts multiples of 16 for the multigrid.
CartesianGrid body_grid(const Scene& scene, double h, const Settings& s) {
  const Domain& d = scene.domain;
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  if (!s.refine_box.empty()) {
    for (int a = 0; a < d.dim; ++a) lo[a] = s.refine_box[a], hi[a] = s.refine_box[d.dim + a];
  } else {
    // Two radii upstream, six downstream; across, symmetric about the body (a grid symmetric
    // about it keeps the discrete body symmetric, which a small lift needs) as far as the
    // nearer side of the box, up to four diameters.
    for (const Body& b : scene.bodies) {
      for (int a = 0; a < d.dim; ++a) {
        const double room = std::min(b.center[a] - d.lo[a], d.hi[a] - b.center[a]);
        const double below = a == 0 ? 2.0 * b.radius : std::min(room, 8.0 * b.radius);
        const double above = a == 0 ? 6.0 * b.radius : below;
        lo[a] = std::min(lo[a], b.center[a] - below);
        hi[a] = std::max(hi[a], b.center[a] + above);
      }
    }
  }
  std::array<std::vector<double>, 3> faces;
  for (int a = 0; a < d.dim; ++a) {
    faces[a] =
        graded_faces(d.lo[a], d.hi[a], lo[a], hi[a], h, s.growth, s.max_spacing_ratio * h, 16);
  }
  return CartesianGrid::from_faces(d.dim, std::move(faces));
}

CartesianGrid make_grid(const Scene& scene, const Resolution& level, const Settings& s) {
  if (!scene.bodies.empty() && level.spacing) return body_grid(scene, *level.spacing, s);
  std::array<double, 3> beta{0.0, 0.0, 0.0};
  for (std::size_t a = 0; a < s.stretch.size() && a < 3; ++a) beta[a] = s.stretch[a];
  return CartesianGrid::stretched(scene.domain.dim, scene.domain.lo, scene.domain.hi,
                                  scene.cells(level), beta);
}

bool has_exact_error(const Scene& s) {
  return s.initial_as<TaylorGreenState>() || s.initial_as<GerstnerState>() ||
         s.initial_as<PoiseuilleState>();
}

class EulerianSolver : public Solver {
 public:
  std::string_view name() const override { return "eulerian"; }
  OptionSchema options() const override { return option_schema(); }

  bool distributed(const Scene&) const override { return true; }
  Support supports(const Scene& scene) const override {
    if (scene.initial_as<StandingWaveState>() || scene.initial_as<DropState>()) {
      return Support::no(fmt::format("a {} needs the fluid around it ('fluid.above')",
                                     initial_name(scene.initial)));
    }
    const Settings s = Settings::from(scene_options(scene));
    if (!scene.bodies.empty()) {
      if (!scene.fluid.viscous()) {
        return Support::no("a body's no-slip wall needs a viscous fluid ('fluid.viscosity')");
      }
      if (scene.domain.dim != 2) return Support::no("immersed bodies are built in 2D only");
      if (s.refine_box.size() != 0 && s.refine_box.size() != 2u * scene.domain.dim) {
        return Support::no(fmt::format("'refine_box' takes {} numbers (lower corner, upper corner)",
                                       2 * scene.domain.dim));
      }
    }
    for (std::size_t a = 0; a < s.stretch.size(); ++a) {
      if (s.stretch[a] != 0.0 && a < 3 && static_cast<int>(a) < scene.domain.dim &&
          scene.domain.periodic(static_cast<int>(a))) {
        return Support::no(
            fmt::format("stretching clusters cells at walls; axis {} is periodic", "xyz"[a]));
      }
    }
    if (s.cut_cells && !scene.bodies.empty() && !s.poisson_auto &&
        s.poisson != PoissonMethod::boomeramg) {
      return Support::no(
          "cut_cells assemble their own pressure operator, which only 'pressure_solver: "
          "boomeramg' (or 'auto') solves");
    }
    if (s.poisson == PoissonMethod::fft) {
      for (int a = 0; a < scene.domain.dim; ++a) {
        if (!scene.domain.periodic(a)) {
          return Support::no("the FFT Poisson solver needs a box periodic in every direction");
        }
      }
    }
    return Support::yes();
  }

  // Read from the built components: this solver's when started on `scene`, else those a solver
  // builds for the scene's first level (without taking a step).
  std::vector<Term> terms(const Scene& scene) const override {
    if (stepper_ && scene_ == &scene) return built_terms();
    EulerianSolver probe;
    probe.build(scene, scene.level("eulerian", 0));
    return probe.built_terms();
  }

  std::vector<StabilityBound> bounds(const Scene& scene, const Resolution& level) const override {
    const CartesianGrid grid = make_grid(scene, level, Settings::from(scene_options(scene)));
    double inverse = 0.0, widest = 0.0;
    for (int a = 0; a < grid.dim(); ++a) {
      double h = INFINITY;
      for (int i = 0; i < grid.cells(a); ++i) {
        h = std::min(h, grid.width(a, i));
        widest = std::max(widest, grid.width(a, i));
      }
      inverse += 1.0 / h;
    }
    const double cfl = level.cfl.value_or(scene.time.cfl);
    const double u = velocity_scale(scene);
    std::vector<StabilityBound> out{
        {"advective CFL", cfl / (u * inverse),
         fmt::format("CFL / (U sum_a 1/h_a), CFL = {:g}, U = {:g} m/s (viscous term implicit)", cfl,
                     u)}};
    // The strict (every mode, every step) limit of AB2/CN from von Neumann's analysis: below the
    // target CFL only at large cell Reynolds numbers, where AB2's growth per step is tiny.
    const double cell_reynolds =
        scene.fluid.viscous() ? u * widest / *scene.fluid.viscosity : INFINITY;
    if (scene.fluid.viscous()) {
      const double limit = ab2_cn_courant_limit(cell_reynolds);
      out.push_back({"AB2/CN von Neumann", limit / (u * inverse),
                     fmt::format("C* / (U sum_a 1/h_a), C* = {:.3g} at cell Reynolds U h / nu = "
                                 "{:.3g} (eulerian/von_neumann.h; above it |G| - 1 ~ C^4 / 4 "
                                 "per step)",
                                 limit, cell_reynolds)});
    }
    // Where round-off grows e^38 by the end: the edge a run of this length can show (inviscid
    // too, where the strict limit is zero).
    const double run = ab2_cn_run_limit(cell_reynolds, scene.time.end * u * inverse);
    out.push_back({"AB2/CN over the run", run / (u * inverse),
                   fmt::format("C_T / (U sum_a 1/h_a), C_T {} {:.3g}: round-off grown e^38 by "
                               "t = {:g} s (eulerian/von_neumann.h)",
                               run < 4.0 ? "=" : ">=", run, scene.time.end)});
    return out;
  }

  Support accepts(const Scene& scene, const Resolution& level) const override {
    const double cfl = level.cfl.value_or(scene.time.cfl);
    if (cfl <= max_courant) return Support::yes();
    return Support::no(
        fmt::format("{} = {:g} is above {:g}, the largest Courant number at which the eulerian "
                    "solver's Adams–Bashforth convection stays stable (eulerian/solver.h)",
                    level.cfl ? "the level's 'cfl'" : "'time.cfl'", cfl, max_courant));
  }

  void start(const Scene& scene, const Resolution& level) override {
    const Support s = supports(scene);
    if (!s.ok)
      throw InputError(
          fmt::format("{}: the eulerian solver cannot run it: {}", scene.file, s.reason));
    const Support a = accepts(scene, level);
    if (!a.ok && !scene.beyond_bounds) {
      throw InputError(fmt::format("{}: {}", scene.file, a.reason));
    }
    build(scene, level);
    stepper_->initialise();
    exact_ = has_exact_error(scene) ? make_exact_flow(scene) : nullptr;
    periodic_box_ = scene.bodies.empty();
    for (int a = 0; a < scene.domain.dim; ++a) periodic_box_ &= scene.domain.periodic(a);
    series_.clear();
    series_.resize(forces_.size());
    measure_forces();
  }

  double time() const override { return stepper_->time(); }

  double stable_dt() const override {
    return level_.cfl.value_or(scene_->time.cfl) / stepper_->advective_rate();
  }

  void advance(double dt) override {
    stepper_->advance(dt);
    measure_forces();
  }

  Diagnostics diagnostics() const override {
    const StepStatistics& st = stepper_->statistics();
    Diagnostics d;
    d.kinetic_energy = kinetic_energy(*layout_, stepper_->velocity_local(), scene_->fluid.density);
    d.values = {{"divergence_max", st.divergence},
                {"poisson_iterations", st.poisson_iterations},
                {"max_velocity", stepper_->max_velocity()}};
    if (stepper_->viscous()) d.values.push_back({"viscous_iterations", st.viscous_iterations});
    if (periodic_box_) {
      d.values.push_back({"enstrophy", enstrophy(*layout_, stepper_->velocity_local())});
    }
    for (std::size_t b = 0; b < forces_.size(); ++b) {
      const ForceRecord& r = series_[b].back();
      const std::string& name = forces_[b].body().name;
      d.values.push_back({"drag_" + name, r.drag});
      d.values.push_back({"lift_" + name, r.lift});
      d.values.push_back({"drag_surface_" + name, r.drag_surface});
      d.values.push_back({"lift_surface_" + name, r.lift_surface});
      d.values.push_back({"pressure_difference_" + name, r.pressure_difference});
    }
    return d;
  }

  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override {
    eulerian::sample_velocity(*layout_, stepper_->velocity_local(), points, out);
  }

  std::optional<std::array<Vec, 3>> staggering() const override {
    const CartesianGrid& g = layout_->grid();
    for (int a = 0; a < layout_->dim(); ++a) {
      if (!g.is_uniform(a)) return std::nullopt;
    }
    return mac_staggering();
  }

  ResolutionInfo resolution() const override { return grid_resolution(*layout_); }

  Metrics metrics() const override {
    const StepStatistics& st = stepper_->statistics();
    const double t = stepper_->time();
    Metrics m;
    m["kinetic_energy"] =
        kinetic_energy(*layout_, stepper_->velocity_local(), scene_->fluid.density);
    m["max_velocity"] = stepper_->max_velocity();
    m["divergence_max"] = st.divergence_max;
    if (periodic_box_) m["enstrophy"] = enstrophy(*layout_, stepper_->velocity_local());
    if (st.steps > 0) {
      m["poisson_iterations_mean"] = static_cast<double>(st.poisson_iterations_sum) / st.steps;
      m["poisson_iterations_max"] = st.poisson_iterations_max;
    }
    if (exact_) {
      m["velocity_error_l2_native"] =
          velocity_error_l2(*layout_, stepper_->velocity_local(), *exact_, t);
      if (!scene_->initial_as<PoiseuilleState>() && st.steps > 0) {
        m["pressure_error_l2_native"] =
            pressure_error_l2(*layout_, stepper_->pressure(), *exact_, scene_->fluid.density,
                              t - 0.5 * stepper_->last_dt());
      }
    }
    if (const auto* wave = dynamic_cast<const Gerstner*>(exact_.get())) {
      m["mean_current_error"] = mean_current_error(*layout_, stepper_->velocity_local(), *wave, t);
    }
    if (!forces_.empty()) add_force_metrics(m);
    return m;
  }

  void write(Output& out) const override {
    write_fields(out, *layout_, stepper_->velocity_local(), stepper_->pressure(),
                 scene_->fluid.density);
  }

  void save(Checkpoint& c) const override {
    stepper_->save(c);
    for (std::size_t b = 0; b < forces_.size(); ++b) {
      const std::string prefix = "eulerian/forces_" + forces_[b].body().name;
      forces_[b].save(c, prefix);
      c.write(prefix + "/series", std::span<const double>(flatten(series_[b])));
    }
  }

  void load(const Checkpoint& c) override {
    stepper_->load(c);
    for (std::size_t b = 0; b < forces_.size(); ++b) {
      const std::string prefix = "eulerian/forces_" + forces_[b].body().name;
      forces_[b].load(c, prefix);
      series_[b] = unflatten(c.array(prefix + "/series"));
    }
    for (BodyForces& f : forces_) {
      f.refresh(stepper_->velocity(), stepper_->pressure(), stepper_->pressure_increment());
    }
  }

 private:
  // The discretisation of the scene at the level, in the state before initialise().
  void build(const Scene& scene, const Resolution& level) {
    forces_.clear();
    stepper_.reset();
    bc_.reset();
    layout_.reset();
    scene_ = &scene;
    level_ = level;
    settings_ = Settings::from(scene_options(scene));
    // The previous start's options go first: a new set skips the options already set.
    pressure_options_ = ScopedPetscOptions();
    viscous_options_ = ScopedPetscOptions();
    pressure_options_ = ScopedPetscOptions(settings_.petsc, "pressure_");
    viscous_options_ = ScopedPetscOptions(settings_.petsc_viscous, "viscous_");
    const CartesianGrid grid = make_grid(scene, level, settings_);
    const auto slabs =
        settings_.poisson == PoissonMethod::fft ? fft_slabs(grid) : std::vector<PetscInt>{};
    layout_ = std::make_unique<Layout>(grid, scene.domain, slabs);
    bc_ = std::make_unique<BoundaryConditions>(scene, *layout_);
    stepper_ = std::make_unique<Stepper>(scene, *layout_, *bc_, settings_);
    for (const std::string& name : scene.monitor.forces) {
      for (const Body& b : scene.bodies) {
        if (b.name == name) forces_.emplace_back(scene, *layout_, b, settings_.force_box_margin);
      }
    }
  }

  std::vector<Term> built_terms() const {
    std::vector<Term> t = stepper_->terms();
    for (Term& term : t) {
      if (term.name != "immersed bodies") continue;
      std::vector<std::string> names;
      for (const BodyForces& f : forces_) names.push_back(f.body().name);
      term.detail +=
          fmt::format("; forces on {} by surface integral and momentum balance",
                      names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", ")));
    }
    return t;
  }

  ForceRecord measure_body(std::size_t b) {
    return forces_[b].measure(stepper_->velocity(), stepper_->pressure(),
                              stepper_->pressure_increment(), stepper_->time());
  }

  void measure_forces() {
    for (std::size_t b = 0; b < forces_.size(); ++b) series_[b].push_back(measure_body(b));
  }

  // The first measured body's coefficients (core/force_series.h), and the recirculation length
  // of a steady wake.
  void add_force_metrics(Metrics& m) const {
    if (parallax::add_force_metrics(*scene_, series_.front(), m)) {
      const double l = forces_.front().recirculation_length();
      if (std::isfinite(l)) m["recirculation_length"] = l;
    }
  }

  const Scene* scene_ = nullptr;
  Resolution level_;
  Settings settings_;
  ScopedPetscOptions pressure_options_, viscous_options_;
  std::unique_ptr<Layout> layout_;
  std::unique_ptr<BoundaryConditions> bc_;
  std::unique_ptr<Stepper> stepper_;
  std::unique_ptr<ExactFlow> exact_;
  bool periodic_box_ = false;       // periodic every way, no body: the enstrophy is monitored
  std::vector<BodyForces> forces_;  // the bodies of monitor.forces
  std::vector<std::vector<ForceRecord>> series_;  // one record per step, per body
};

}  // namespace

std::unique_ptr<Solver> make_solver() {
  return std::make_unique<EulerianSolver>();
}

}  // namespace parallax::eulerian
