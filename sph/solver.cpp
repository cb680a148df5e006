#include "sph/solver.h"

#include <fmt/format.h>
#include <omp.h>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/parallel.h"
#include "sph/diagnostics.h"
#include "sph/packing.h"
#include "sph/setup.h"
#include "sph/terms.h"
#include "sph/time_step.h"
#include "sph/walls.h"

namespace parallax::sph {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<double> interleave(const Axes& a, long n) {
  std::vector<double> out(3 * n);
  for (long i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) out[3 * i + d] = a[d][i];
  }
  return out;
}

}  // namespace

OptionSchema SphSolver::options() const {
  return sph_option_schema();
}

Support SphSolver::supports(const Scene& scene) const {
  if (!scene.bodies.empty() && scene.domain.dim != 2) {
    return Support::no("SPH builds bodies (circles) in 2D only");
  }
  for (int s = 0; s < 2 * scene.domain.dim; ++s) {
    const Boundary& b = scene.domain.sides[s];
    if (b.kind == BoundaryKind::inflow && b.profile == InflowProfile::exact) {
      return Support::no(
          fmt::format("the {} side's inflow carries an exact solution: SPH's "
                      "inflow buffers take uniform or parabolic profiles",
                      side_name(static_cast<Side>(s))));
    }
  }
  if (scene.initial_as<GerstnerState>() && scene.domain.dim != 2) {
    return Support::no("the Gerstner wave is two-dimensional");
  }
  if (scene.initial_as<StandingWaveState>() || scene.initial_as<DropState>()) {
    return Support::no(fmt::format(
        "the '{}' start (an interface at rest between two fluids) is built for the Eulerian "
        "volume of fluid only",
        initial_name(scene.initial)));
  }
  return Support::yes();
}

// The interactions a system runs are chosen by its settings (sph/settings.h, resolved once by
// resolve_settings): those of the built system when started on the scene, else those start would
// resolve for the scene's first level.
std::vector<Term> SphSolver::terms(const Scene& scene) const {
  if (system_ && scene_ == &scene) return describe_terms(scene, system_->settings);
  return describe_terms(scene, resolve_settings(scene, representative_level(scene)));
}

std::vector<StabilityBound> SphSolver::bounds(const Scene& scene, const Resolution& level) const {
  return scene_bounds(scene, resolve_settings(scene, level));
}

void SphSolver::start(const Scene& scene, const Resolution& level) {
  if (ranks() > 1) {
    throw InputError(
        fmt::format("{}: the sph solver runs on one MPI rank with OpenMP threads "
                    "(set OMP_NUM_THREADS); this run has {} ranks",
                    scene.file, ranks()));
  }
  const Support support = supports(scene);
  if (!support.ok) throw InputError(fmt::format("{}: sph: {}", scene.file, support.reason));
  scene_ = &scene;
  const Settings settings = resolve_settings(scene, level);
  if (is_root()) {
    for (const auto& w : settings.warnings) fmt::print(stderr, "sph: warning: {}\n", w);
  }
  system_ = make_system(settings, particle_region(scene, settings));
  build_walls(scene, settings, system_->walls);
  build_bodies(scene, settings, system_->walls);
  system_->sort_walls();
  place_fluid(scene, *system_);
  open_.reset();
  body_forces_.reset();
  force_series_.clear();
  system_->drift_hooks.clear();
  if (scene.domain.has(BoundaryKind::inflow) || scene.domain.has(BoundaryKind::outflow)) {
    open_ = std::make_unique<OpenBoundaries>(scene, settings);
    open_->place(*system_);
    system_->drift_hooks.push_back([open = open_.get()](System& s) {
      const double t0 = omp_get_wtime();
      const bool changed = open->exchange(s);
      s.profile.buffers += omp_get_wtime() - t0;
      return changed;
    });
  }
  if (!scene.bodies.empty()) {
    system_->drift_hooks.push_back([&scene](System& s) {
      const double t0 = omp_get_wtime();
      check_no_crossing(scene, s);
      s.profile.forces += omp_get_wtime() - t0;
      return false;
    });
  }
  for (const Body& b : scene.bodies) {
    if (!scene.monitor.forces.empty() && b.name == scene.monitor.forces.front()) {
      body_forces_ = std::make_unique<BodyForces>(scene, settings, b);
    }
  }
  system_->fluid.measure_body = body_forces_ != nullptr;
  system_->fluid.resize_work();
  wave_.reset();
  if (scene.initial_as<GerstnerState>()) {
    wave_ = std::make_unique<WaveRecord>(scene, system_->fluid);
  }
  system_->sort_fluid();
  dynamics_ = std::make_unique<Dynamics>(scene, settings, open_.get());
  if (settings.relaxed_arrangement) {
    relax_arrangement(*system_, dynamics_->interactions());
    reassign_fields(scene, *system_);
    system_->sort_fluid();
  }
  integrator_ = make_integrator(settings.integrator);
  initial_rates(*system_, *dynamics_);
  system_->profile = Profile{};
  advance_seconds_ = 0.0;
  measure_forces();
}

void SphSolver::measure_forces() {
  if (!body_forces_) return;
  const double t0 = omp_get_wtime();
  system_->equation_of_state();
  force_series_.push_back(body_forces_->measure(*system_, dynamics_->interactions()));
  if (steady_scene(*scene_) && system_->time >= 0.75 * scene_->time.end) {
    body_forces_->sample_wake(*system_, dynamics_->interactions());
  }
  system_->profile.forces += omp_get_wtime() - t0;
}

double SphSolver::stable_dt() const {
  return step_bounds(*system_).dt();
}

void SphSolver::advance(double dt) {
  const auto t0 = Clock::now();
  integrator_->step(*system_, *dynamics_, dt);
  if (wave_) wave_->sample(*system_);
  measure_forces();
  advance_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

Diagnostics SphSolver::diagnostics() const {
  const FluidSummary f = summarize(*system_);
  Diagnostics d{f.kinetic_energy,
                {{"max_velocity", f.max_velocity},
                 {"density_error", f.density_error},
                 {"particles_lost", static_cast<double>(system_->lost)}}};
  if (scene_->initial_as<ColumnState>()) {
    d.values.push_back({"front_position", front_position(*system_, *scene_)});
  }
  if (open_) open_->add_diagnostics(*system_, d.values);
  if (body_forces_ && !force_series_.empty()) {
    const ForceRecord& r = force_series_.back();
    const std::string& name = body_forces_->body().name;
    d.values.push_back({"drag_" + name, r.drag});
    d.values.push_back({"lift_" + name, r.lift});
    d.values.push_back({"drag_surface_" + name, r.drag_surface});
    d.values.push_back({"lift_surface_" + name, r.lift_surface});
    d.values.push_back({"pressure_difference_" + name, r.pressure_difference});
  }
  if (const auto z = enstrophy()) d.values.push_back({"enstrophy", *z});
  if (scene_->domain.has(BoundaryKind::free_surface)) {
    system_->equation_of_state();
    dynamics_->interactions().concentration(*system_);
    d.values.push_back(
        {"free_surface_particles", static_cast<double>(free_surface_particles(*system_))});
    d.values.push_back(
        {"particles_outside_box", static_cast<double>(particles_outside_box(*system_, *scene_))});
  }
  return d;
}

std::optional<double> SphSolver::enstrophy() const {
  if (!scene_->bodies.empty()) return std::nullopt;
  for (int a = 0; a < scene_->domain.dim; ++a) {
    if (!scene_->domain.periodic(a)) return std::nullopt;
  }
  system_->equation_of_state();
  return dynamics_->interactions().enstrophy(*system_);
}

void SphSolver::sample_velocity(std::span<const Vec> points, std::span<Vec> out) const {
  System& s = *system_;
  s.fluid.u_sweep = s.fluid.u;
  dynamics_->walls(s);
  dynamics_->interactions().velocity_at(s, points, out);
}

std::optional<double> SphSolver::surface_elevation(double x) const {
  system_->equation_of_state();
  return sph::surface_elevation(*system_, dynamics_->interactions(), x);
}

ResolutionInfo SphSolver::resolution() const {
  ResolutionInfo r;
  r.particles = system_->fluid.size();
  r.unknowns = r.particles;
  r.h = system_->settings.dx;
  r.unit = "particle";
  return r;
}

Metrics SphSolver::metrics() const {
  const System& s = *system_;
  const FluidSummary f = summarize(s);
  const Profile& p = s.profile;
  Metrics m{{"kinetic_energy", f.kinetic_energy},
            {"max_velocity", f.max_velocity},
            {"density_error_max", f.density_error},
            {"particles_lost", static_cast<double>(s.lost)},
            {"neighbour_search_seconds", p.neighbours},
            {"interaction_seconds", p.interactions},
            {"integration_seconds", p.integration},
            {"particles_splashed_out", static_cast<double>(s.splashed_out)},
            {"particles_leaked", static_cast<double>(s.lost - s.splashed_out)}};
  if (advance_seconds_ > 0.0) m["interactions_per_second"] = p.pairs / advance_seconds_;
  if (const auto z = enstrophy()) m["enstrophy"] = *z;
  if (p.targets > 0.0) m["neighbours_per_particle"] = p.pairs / p.targets;
  if (scene_->initial_as<HydrostaticState>()) {
    m["pressure_profile_error"] = pressure_profile_error(s, *scene_);
  }
  if (wave_) wave_->add_metrics(s, m);
  if (open_) open_->add_metrics(s, m);
  if (open_ || body_forces_) {
    m["buffer_seconds"] = p.buffers;
    m["force_seconds"] = p.forces;
  }
  if (body_forces_ && !force_series_.empty() && add_force_metrics(*scene_, force_series_, m)) {
    const double l = body_forces_->recirculation_length();
    if (std::isfinite(l)) m["recirculation_length"] = l;
  }
  return m;
}

void SphSolver::write(Output& out) const {
  System& s = *system_;
  s.equation_of_state();
  dynamics_->interactions().concentration(s);
  const long n = s.fluid.size();
  const std::vector<double> xyz = interleave(s.fluid.x, n), u = interleave(s.fluid.u, n);
  const FieldView fields[] = {{"velocity", Centering::node, 3, u},
                              {"pressure", Centering::node, 1, s.fluid.p},
                              {"density", Centering::node, 1, s.fluid.rho},
                              {"div_r", Centering::node, 1, s.fluid.div_r},
                              {"id", Centering::node, 1, s.fluid.id}};
  out.particles("sph", xyz, fields);
  if (!s.has_walls()) return;
  const std::vector<double> wxyz = interleave(s.walls.x, s.walls.size());
  const FieldView wall_fields[] = {{"pressure", Centering::node, 1, s.walls.p}};
  out.particles("sph_walls", wxyz, wall_fields);
}

void SphSolver::save(Checkpoint& c) const {
  System& s = *system_;
  c.write("sph/time", s.time);
  c.write("sph/lost", s.lost);
  std::vector<double> where(s.lost_beyond.begin(), s.lost_beyond.end());
  where.push_back(static_cast<double>(s.lost_non_finite));
  where.push_back(static_cast<double>(s.splashed_out));
  c.write("sph/lost_where", where);
  c.write("sph/initial_count", s.initial_count);
  // The work counted so far (neighbours_per_particle): a restarted run's metric covers every step.
  c.write("sph/profile_work", std::vector<double>{s.profile.pairs, s.profile.targets});
  for (const auto& [name, column] : s.fluid.state_columns()) {
    c.write("sph/fluid/" + name, std::span<const double>(*column));
  }
  if (wave_) wave_->save(c);
  if (open_) open_->save(c);
  if (body_forces_) {
    c.write("sph/force_series", std::span<const double>(flatten(force_series_)));
    body_forces_->save(c);
  }
}

void SphSolver::load(const Checkpoint& c) {
  System& s = *system_;
  s.time = c.number("sph/time");
  s.lost = c.integer("sph/lost");
  if (c.has("sph/lost_where")) {
    const std::vector<double> where = c.array("sph/lost_where");
    for (int side = 0; side < 6; ++side) s.lost_beyond[side] = std::lround(where.at(side));
    s.lost_non_finite = std::lround(where.at(6));
    s.splashed_out = std::lround(where.at(7));
  }
  s.initial_count = c.integer("sph/initial_count");
  if (c.has("sph/profile_work")) {
    const std::vector<double> work = c.array("sph/profile_work");
    s.profile.pairs = work.at(0);
    s.profile.targets = work.at(1);
  }
  for (const auto& [name, column] : s.fluid.state_columns()) *column = c.array("sph/fluid/" + name);
  s.fluid.resize_work();
  s.restore_cells();
  s.measure_maxima();
  if (wave_) wave_->load(c);
  if (open_) open_->load(c);
  if (body_forces_) {
    force_series_ = unflatten(c.array("sph/force_series"));
    body_forces_->load(c);
  }
}

}  // namespace parallax::sph
