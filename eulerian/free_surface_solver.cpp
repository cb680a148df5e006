#include "eulerian/free_surface_solver.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/analytic/standing_wave.h"
#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/parallel.h"
#include "core/scales.h"
#include "eulerian/diagnostics.h"
#include "eulerian/fields.h"
#include "eulerian/settings.h"
#include "eulerian/two_phase.h"

namespace parallax::eulerian {

bool two_phase(const Scene& scene) {
  return scene.fluid.above || scene.domain.has(BoundaryKind::free_surface);
}

namespace {

// The scene the boundary conditions read: a free-surface side is open to the fluid above, p = 0
// and du/dn = 0 there (an outflow through which the gas comes and goes).
Scene open_top(const Scene& scene) {
  Scene s = scene;
  for (Boundary& b : s.domain.sides) {
    if (b.kind == BoundaryKind::free_surface) b.kind = BoundaryKind::outflow;
  }
  return s;
}

class FreeSurfaceSolver : public Solver {
 public:
  std::string_view name() const override { return "eulerian"; }
  OptionSchema options() const override { return option_schema(); }
  bool distributed(const Scene&) const override { return true; }

  Support supports(const Scene& scene) const override {
    if (!scene.bodies.empty()) return Support::no("bodies in a two-phase flow are not built yet");
    if (scene.domain.has(BoundaryKind::inflow)) {
      return Support::no(
          "the two-phase solver takes walls, periodic, exact and free-surface sides");
    }
    if (!scene.initial_as<StandingWaveState>() && !scene.initial_as<ColumnState>() &&
        !scene.initial_as<HydrostaticState>() && !scene.initial_as<GerstnerState>() &&
        !scene.initial_as<DropState>()) {
      return Support::no(
          fmt::format("the two-phase solver starts from 'standing_wave', 'column', "
                      "'hydrostatic', 'gerstner' or 'drop', not '{}'",
                      initial_name(scene.initial)));
    }
    if (scene.fluid.surface_tension && scene.domain.dim != 2) {
      return Support::no("surface tension's height-function curvature is built in 2D only");
    }
    if (scene.domain.dim != 2 &&
        (scene.initial_as<GerstnerState>() || scene.initial_as<ColumnState>())) {
      return Support::no("the Gerstner wave and the dam break are two-dimensional here");
    }
    const Settings s = Settings::from(scene_options(scene));
    if (s.poisson == PoissonMethod::fft && !s.poisson_auto) {
      return Support::no("the variable-density pressure equation is solved by CG + BoomerAMG");
    }
    for (double beta : s.stretch) {
      if (beta != 0.0) return Support::no("the volume of fluid runs on uniform grids");
    }
    return Support::yes();
  }

  std::vector<Term> terms(const Scene& scene) const override {
    if (stepper_ && scene_ == &scene) return stepper_->terms();
    FreeSurfaceSolver probe;
    probe.build(scene, scene.level("eulerian", 0));
    return probe.stepper_->terms();
  }

  std::vector<StabilityBound> bounds(const Scene& scene, const Resolution& level) const override {
    FreeSurfaceSolver probe;
    probe.build(scene, level);
    probe.stepper_->initialise();
    const Layout& l = *probe.layout_;
    double inverse = 0.0, inverse_h2 = 0.0, h_min = INFINITY;
    for (int a = 0; a < l.dim(); ++a) {
      double h = INFINITY;
      for (int i = 0; i < l.axis(a).n(); ++i) h = std::min(h, l.axis(a).width(i));
      inverse += 1.0 / h, inverse_h2 += 1.0 / (h * h), h_min = std::min(h_min, h);
    }
    const double cfl = level.cfl.value_or(scene.time.cfl), u = velocity_scale(scene);
    std::vector<StabilityBound> out{
        {"advective and VOF CFL", 0.5 * std::min(cfl, 1.0) / (u * inverse),
         fmt::format("min(CFL, 1) / (2 U sum_a 1/h_a), U = {:g} m/s (Weymouth & Yue's bound "
                     "1/2)",
                     u)}};
    const TwoFluids& f = probe.stepper_->fluids();
    if (f.viscous()) {
      const double nu = probe.stepper_->largest_viscous_diffusivity();
      out.push_back({"explicit viscous (AB2)", 1.0 / (4.0 * nu * inverse_h2),
                     fmt::format("1 / (4 nu_eff sum_a 1/h_a^2), nu_eff = {:.3g} m^2/s, the "
                                 "largest mu near a face over its density at t = 0",
                                 nu)});
    }
    if (scene.gravity) {
      out.push_back({"surface and gravity",
                     std::sqrt(h_min / (std::numbers::pi * scene.gravity->norm())),
                     "sqrt(h / (pi g)): the shortest gravity wave the grid holds, omega dt <= 1"});
    }
    return out;
  }

  Support accepts(const Scene& scene, const Resolution& level) const override {
    const double cfl = level.cfl.value_or(scene.time.cfl);
    if (cfl <= 1.0) return Support::yes();
    return Support::no(fmt::format(
        "'cfl' = {:g} is above 1: the two-phase solver's Adams–Bashforth convection and its "
        "VOF (at most 1/2 of a cell per step, which 'cfl' 1 gives) hold no larger step",
        cfl));
  }

  void start(const Scene& scene, const Resolution& level) override {
    const Support s = supports(scene);
    if (!s.ok) {
      throw InputError(
          fmt::format("{}: the eulerian solver cannot run it: {}", scene.file, s.reason));
    }
    const Support a = accepts(scene, level);
    if (!a.ok && !scene.beyond_bounds)
      throw InputError(fmt::format("{}: {}", scene.file, a.reason));
    build(scene, level);
    stepper_->initialise();
    liquid_volume_0_ = stepper_->vof().liquid_volume();
    overshoot_ = 0.0;
    amplitude_error_max_ = 0.0;
    wave_.reset();
    if (const auto* w = scene.initial_as<StandingWaveState>()) {
      const TwoFluids& f = stepper_->fluids();
      const double k = 2.0 * std::numbers::pi / w->wavelength;
      // Prosperetti's solution holds for one kinematic viscosity; the liquid's is taken.
      const double nu = scene.fluid.viscous() ? *scene.fluid.viscosity : 0.0;
      if (nu > 0.0 && scene.gravity) {
        wave_.emplace(k, nu, f.rho_l, f.rho_g, scene.gravity->norm());
      }
      track_wave();
    }
    track_fraction();
  }

  double time() const override { return stepper_->time(); }
  double stable_dt() const override {
    return stepper_->stable_dt(level_.cfl.value_or(scene_->time.cfl));
  }

  void advance(double dt) override {
    stepper_->advance(dt);
    track_fraction();
    if (scene_->initial_as<StandingWaveState>()) track_wave();
  }

  Diagnostics diagnostics() const override {
    const TwoPhaseStatistics& st = stepper_->statistics();
    Diagnostics d;
    d.kinetic_energy = stepper_->kinetic_energy();
    d.values = {{"divergence_max", st.divergence},
                {"poisson_iterations", static_cast<double>(st.poisson_iterations)},
                {"max_velocity", stepper_->max_velocity()},
                {"liquid_volume_error", volume_error()},
                {"volume_fraction_overshoot", overshoot_}};
    if (scene_->initial_as<StandingWaveState>()) {
      d.values.push_back({"surface_amplitude", amplitude_});
      if (wave_) d.values.push_back({"surface_amplitude_reference", wave_->amplitude(time())});
    }
    if (scene_->initial_as<ColumnState>()) d.values.push_back({"front_position", front()});
    return d;
  }

  // The height of the liquid's column above x: the floor plus sum_j c dy over the cells at x (a
  // surface that is a graph of x).
  std::optional<double> surface_elevation(double x) const override {
    const Layout& l = *layout_;
    if (l.dim() != 2) return std::nullopt;
    const int i = l.axis(0).cell(x);
    ReadArray c(stepper_->vof().fraction());
    const IndexBox& owned = l.owned_cells();
    const Strides at(owned);
    double h = 0.0;
    if (i >= owned.lo[0] && i < owned.hi[0]) {
      for (int j = owned.lo[1]; j < owned.hi[1]; ++j) h += c[at.at(i, j, 0)] * l.axis(1).width(j);
    }
    return l.axis(1).lo() + sum_all(h);
  }

  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override {
    eulerian::sample_velocity(*layout_, stepper_->velocity_local(), points, out);
  }

  std::optional<std::array<Vec, 3>> staggering() const override { return mac_staggering(); }
  ResolutionInfo resolution() const override { return grid_resolution(*layout_); }

  Metrics metrics() const override {
    const TwoPhaseStatistics& st = stepper_->statistics();
    Metrics m{{"kinetic_energy", stepper_->kinetic_energy()},
              {"max_velocity", stepper_->max_velocity()},
              {"divergence_max", st.divergence_max},
              {"liquid_volume_error", volume_error()},
              {"volume_fraction_overshoot", overshoot_}};
    if (st.steps > 0) {
      m["poisson_iterations_mean"] = static_cast<double>(st.poisson_iterations_sum) / st.steps;
      m["poisson_iterations_max"] = st.poisson_iterations_max;
    }
    if (wave_) m["amplitude_error_max"] = amplitude_error_max_;
    if (const auto* drop = scene_->initial_as<DropState>(); drop && scene_->fluid.surface_tension) {
      add_drop_metrics(*drop, m);
    }
    return m;
  }

  void write(Output& out) const override {
    write_fields(out, *layout_, stepper_->velocity_local(), stepper_->pressure(), 1.0,
                 stepper_->vof().fraction());
  }

  void save(Checkpoint& c) const override {
    stepper_->save(c);
    c.write("eulerian/liquid_volume_0", liquid_volume_0_);
    c.write("eulerian/volume_fraction_overshoot", overshoot_);
    c.write("eulerian/amplitude_error_max", amplitude_error_max_);
  }

  void load(const Checkpoint& c) override {
    stepper_->load(c);
    liquid_volume_0_ = c.number("eulerian/liquid_volume_0");
    overshoot_ = c.number("eulerian/volume_fraction_overshoot");
    amplitude_error_max_ = c.number("eulerian/amplitude_error_max");
    if (scene_->initial_as<StandingWaveState>()) track_wave();
  }

 private:
  void build(const Scene& scene, const Resolution& level) {
    stepper_.reset();
    bc_.reset();
    layout_.reset();
    scene_ = &scene;
    level_ = level;
    settings_ = Settings::from(scene_options(scene));
    pressure_options_ = ScopedPetscOptions();
    pressure_options_ = ScopedPetscOptions(settings_.petsc, "pressure_");
    const CartesianGrid grid = CartesianGrid::stretched(
        scene.domain.dim, scene.domain.lo, scene.domain.hi, scene.cells(level), {0.0, 0.0, 0.0});
    layout_ = std::make_unique<Layout>(grid, scene.domain, std::vector<PetscInt>{});
    bc_scene_ = open_top(scene);
    bc_ = std::make_unique<BoundaryConditions>(bc_scene_, *layout_);
    stepper_ = std::make_unique<TwoPhaseStepper>(scene, *layout_, *bc_, settings_);
  }

  // The surge's front on the floor: the left wall plus the liquid's length in the lowest row of
  // cells, sum_i c dx (the row's water is one piece from the wall at the column's side).
  double front() const {
    const Layout& l = *layout_;
    ReadArray c(stepper_->vof().fraction());
    const IndexBox& owned = l.owned_cells();
    const Strides at(owned);
    double length = 0.0;
    if (owned.lo[1] == 0) {
      for_each(owned, [&](int i, int j, int k) {
        if (j == 0) length += c[at.at(i, j, k)] * l.axis(0).width(i);
      });
    }
    return l.axis(0).lo() + sum_all(length);
  }

  // A drop at rest: the pressure jump between its centre and the box's corner against Laplace's
  // sigma / R (sigma 2 / R in 3D), and the largest velocity in capillary units, u mu_l / sigma.
  void add_drop_metrics(const DropState& drop, Metrics& m) const {
    const Layout& l = *layout_;
    const double sigma = *scene_->fluid.surface_tension;
    const double laplace = sigma * (l.dim() - 1) / drop.radius;
    int inside[3] = {0, 0, 0};
    for (int a = 0; a < l.dim(); ++a) inside[a] = l.axis(a).cell(drop.center[a]);
    ReadArray p(stepper_->pressure());
    const IndexBox& owned = l.owned_cells();
    const Strides at(owned);
    double p_in = 0.0, p_out = 0.0;
    for_each(owned, [&](int i, int j, int k) {
      if (i == inside[0] && j == inside[1] && k == inside[2]) p_in = p[at.at(i, j, k)];
      if (i == 0 && j == 0 && k == 0) p_out = p[at.at(i, j, k)];
    });
    m["laplace_pressure_error"] = std::abs((sum_all(p_in) - sum_all(p_out)) / laplace - 1.0);
    const double mu = stepper_->fluids().mu_l;
    if (mu > 0.0) m["capillary_number_max"] = stepper_->max_velocity() * mu / sigma;
  }

  double volume_error() const {
    return std::abs(stepper_->vof().liquid_volume() - liquid_volume_0_) / liquid_volume_0_;
  }

  void track_fraction() {
    const auto r = stepper_->vof().range();
    overshoot_ = std::max({overshoot_, -r[0], r[1] - 1.0});
  }

  void track_wave() {
    const auto* w = scene_->initial_as<StandingWaveState>();
    amplitude_ = stepper_->surface_mode(w->wavelength) / w->amplitude;
    if (wave_) {
      amplitude_error_max_ =
          std::max(amplitude_error_max_, std::abs(amplitude_ - wave_->amplitude(time())));
    }
  }

  const Scene* scene_ = nullptr;
  Scene bc_scene_;
  Resolution level_;
  Settings settings_;
  ScopedPetscOptions pressure_options_;
  std::unique_ptr<Layout> layout_;
  std::unique_ptr<BoundaryConditions> bc_;
  std::unique_ptr<TwoPhaseStepper> stepper_;
  std::optional<ViscousStandingWave> wave_;  // Prosperetti's a(t) / a0, for a standing wave
  double liquid_volume_0_ = 1.0, overshoot_ = 0.0, amplitude_ = 1.0, amplitude_error_max_ = 0.0;
};

}  // namespace

std::unique_ptr<Solver> make_free_surface_solver() {
  return std::make_unique<FreeSurfaceSolver>();
}

}  // namespace parallax::eulerian
