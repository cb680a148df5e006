#include "sph/settings.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/scales.h"

namespace parallax::sph {

namespace {

// The fluid's extent along gravity: a tank's depth, a column's height, else the box height.
double fluid_height(const Scene& s) {
  if (const auto* h = s.initial_as<HydrostaticState>()) return h->depth;
  if (const auto* c = s.initial_as<ColumnState>()) return c->hi[1] - c->lo[1];
  return s.domain.length(1);
}

}  // namespace

double Settings::volume() const {
  return std::pow(dx, dim);
}

KernelKind kernel_kind(const std::string& name) {
  if (name == "cubic_spline") return KernelKind::cubic_spline;
  if (name == "wendland_c4") return KernelKind::wendland_c4;
  return KernelKind::wendland_c2;
}

const char* kernel_label(KernelKind kind) {
  switch (kind) {
    case KernelKind::cubic_spline:
      return CubicSpline::name;
    case KernelKind::wendland_c4:
      return WendlandC4::name;
    default:
      return WendlandC2::name;
  }
}

OptionSchema sph_option_schema() {
  using K = OptionKind;
  return {
      {"kernel",
       K::choice,
       std::string("wendland_c2"),
       "smoothing kernel",
       {"wendland_c2", "wendland_c4", "cubic_spline"}},
      {"h_over_dx",
       K::number,
       1.3,
       "smoothing length over particle spacing (the cubic spline pairs above 1.5)",
       {},
       1.0,
       2.5},
      {"sound_speed_factor",
       K::number,
       10.0,
       "c0 = factor * max(U, sqrt(g H), sqrt(f L)) unless fluid.sound_speed is given",
       {},
       1.0,
       1000.0},
      {"artificial_viscosity",
       K::number,
       0.02,
       "Monaghan alpha for an inviscid fluid (a viscous fluid uses Morris' laminar term); 0: none",
       {},
       0.0,
       10.0},
      {"delta", K::number, 0.1, "delta-SPH density diffusion coefficient; 0: none", {}, 0.0, 1.0},
      {"integrator",
       K::choice,
       std::string("verlet"),
       "verlet: the seed's two-stage (drift-kick-drift); symplectic: kick-drift-kick",
       {"verlet", "symplectic"}},
      {"regularity",
       K::choice,
       std::string("shifting"),
       "shifting: Lind et al. 2012 particle shifting; none",
       {"shifting", "none"}},
      {"shifting_coefficient", K::number, 2.0, "A in dr = -A h |u| dt grad C", {}, 0.0, 100.0},
      {"arrangement",
       K::choice,
       std::string("lattice"),
       "initial particles: lattice, or relaxed (perturbed and packed; no free surface)",
       {"lattice", "relaxed"}},
      {"background_pressure",
       K::number,
       0.0,
       "outflow buffers' reference pressure over rho0 U^2 (U the inflow's peak): the level the "
       "pressure settles to; a positive level keeps negative pressures (and clumping) away, but "
       "its discrete sum over disordered neighbours pushes particles (tensile_control instead)",
       {},
       0.0,
       1000.0},
      {"pressure_gradient",
       K::choice,
       std::string("conservative"),
       "conservative: sum m_b (p_a/rho_a^2 + p_b/rho_b^2) grad W; tensile_control: the difference "
       "form (p_b - p_a)/(rho_a rho_b) where p_a < 0 (Sun et al. 2018), against clumping at "
       "negative pressure",
       {"conservative", "tensile_control"}},
      {"cell_skin",
       K::number,
       0.05,
       "neighbour-cell margin as a fraction of the kernel support",
       {},
       0.0,
       1.0},
  };
}

Options sph_options(const Scene& scene) {
  if (const SolverBlock* block = scene.solver("sph")) return block->options;
  return default_options(sph_option_schema());
}

double particle_spacing(const Scene& scene, const Resolution& level) {
  if (level.spacing) return *level.spacing;
  if (level.cells.empty() || level.cells[0] <= 0) {
    throw InputError(fmt::format("{}: an sph level gives 'spacing' or 'cells'", scene.file));
  }
  return scene.domain.length(0) / level.cells[0];
}

double speed_of_sound(const Scene& scene, const Options& options) {
  if (scene.fluid.sound_speed) return *scene.fluid.sound_speed;
  double u = velocity_scale(scene);
  if (scene.gravity) u = std::max(u, std::sqrt(scene.gravity->norm() * fluid_height(scene)));
  if (scene.body_force) {
    u = std::max(u, std::sqrt(scene.body_force->norm() * scene.domain.length(0)));
  }
  return options.number("sound_speed_factor") * u;
}

Settings resolve_settings(const Scene& scene, const Resolution& level) {
  const Options o = sph_options(scene);
  Settings s;
  s.dim = scene.domain.dim;
  s.kernel = kernel_kind(o.text("kernel"));
  s.dx = particle_spacing(scene, level);
  s.h_over_dx = o.number("h_over_dx");
  s.h = s.h_over_dx * s.dx;
  // Pairing (clumping) is a property of kernels whose Fourier transform goes negative, such as the
  // cubic B-spline from h/dx of about 1.5; the Wendland kernels are free of it at every h
  // (Dehnen & Aly 2012, MNRAS 425:1068, linear analysis and tests): the warning is the spline's.
  if (s.h_over_dx > 1.5 && s.kernel == KernelKind::cubic_spline) {
    s.warnings.push_back(
        fmt::format("h/dx = {:g} is above 1.5 with the cubic spline: particles tend to pair "
                    "(seed notes §11.2.1; the Wendland kernels do not pair at any h)",
                    s.h_over_dx));
  }
  s.rho0 = scene.fluid.density;
  s.c0 = speed_of_sound(scene, o);
  s.nu = scene.fluid.viscous() ? *scene.fluid.viscosity : 0.0;
  s.alpha = scene.fluid.viscous() ? 0.0 : o.number("artificial_viscosity");
  s.delta = o.number("delta");
  s.hydrostatic_correction = scene.gravity.has_value() && s.delta > 0.0;
  s.integrator =
      o.text("integrator") == "symplectic" ? IntegratorKind::symplectic : IntegratorKind::verlet;
  s.shifting = o.text("regularity") == "shifting" && o.number("shifting_coefficient") > 0.0;
  s.shifting_coefficient = o.number("shifting_coefficient");
  s.skin = o.number("cell_skin");
  if (scene.domain.has(BoundaryKind::outflow)) {
    double u = 0.0;
    for (const Boundary& b : scene.domain.sides) {
      if (b.kind == BoundaryKind::inflow) u = std::max(u, std::abs(b.inflow_velocity));
    }
    s.outflow_pressure = o.number("background_pressure") * s.rho0 * u * u;
  }
  s.tensile_control = o.text("pressure_gradient") == "tensile_control";
  s.relaxed_arrangement = o.text("arrangement") == "relaxed";
  if (s.relaxed_arrangement &&
      (scene.domain.has(BoundaryKind::free_surface) || scene.initial_as<GerstnerState>())) {
    throw InputError(
        fmt::format("{}: solvers.sph.arrangement = relaxed needs a scene without a "
                    "free surface (it would spread the surface); use lattice",
                    scene.file));
  }
  // Weak compressibility holds while the flow is slow against c0 (|rho/rho0 - 1| ~ Ma^2).
  double inflow = 0.0;
  for (int side = 0; side < 2 * scene.domain.dim; ++side) {
    const Boundary& b = scene.domain.sides[side];
    if (b.kind == BoundaryKind::inflow) inflow = std::max(inflow, std::abs(b.inflow_velocity));
  }
  if (inflow > s.c0 / 3.0) {
    throw InputError(fmt::format(
        "{}: the inflow's peak speed {:g} m/s is above c0/3 = {:.4g} m/s (c0 = {:.4g} m/s): at "
        "a Mach number above 1/3 the weakly compressible model no longer holds the density "
        "near rho0; raise solvers.sph.sound_speed_factor or fluid.sound_speed",
        scene.file, inflow, s.c0 / 3.0, s.c0));
  }
  if (inflow > s.c0 / 10.0) {
    s.warnings.push_back(fmt::format(
        "the inflow's peak speed {:g} m/s is above c0/10 = {:.4g} m/s: density errors of "
        "order Ma^2 = {:.2g}",
        inflow, s.c0 / 10.0, inflow * inflow / (s.c0 * s.c0)));
  }
  s.cfl = level.cfl.value_or(scene.time.cfl);
  if (scene.gravity) s.acceleration += *scene.gravity;
  if (scene.body_force) s.acceleration += *scene.body_force;
  return s;
}

}  // namespace parallax::sph
