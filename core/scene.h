#pragma once
// A scene: the physics and geometry of one flow, stated once for every solver (docs/scenes.md).
// Values are SI. The scene decides which terms exist: no viscosity means no viscous operator, no
// gravity means no gravity term, no bodies means no immersed boundary.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/options.h"
#include "core/sweep_spec.h"
#include "core/vec.h"

namespace parallax {

// The lighter fluid above a free surface, for solvers that carry both phases (the Eulerian volume
// of fluid). Air by default: 1.2 kg/m^3, a dynamic viscosity 1.8e-5 Pa s (kinematic 1.5e-5 m^2/s)
// when the liquid is viscous, inviscid when it is not.
struct UpperFluid {
  double density = 1.2;             // kg/m^3
  std::optional<double> viscosity;  // kinematic, m^2/s
};

struct Fluid {
  double density = 1.0;                   // kg/m^3
  std::optional<double> viscosity;        // kinematic, m^2/s; absent or zero: inviscid
  std::optional<double> sound_speed;      // m/s; weakly compressible solvers only
  std::optional<UpperFluid> above;        // given: the scene has two phases (fluid.above)
  std::optional<double> surface_tension;  // N/m, on the surface between the two phases
  bool viscous() const { return viscosity && *viscosity > 0.0; }
  // The fluid above, as given or air.
  UpperFluid upper() const;
};

// Sides of the box: -x, +x, -y, +y, -z, +z.
enum class Side { left, right, bottom, top, back, front };
inline constexpr std::array<Side, 6> all_sides = {Side::left, Side::right, Side::bottom,
                                                  Side::top,  Side::back,  Side::front};
const char* side_name(Side s);
inline int side_axis(Side s) {
  return static_cast<int>(s) / 2;
}
inline bool side_is_upper(Side s) {
  return static_cast<int>(s) % 2 == 1;
}

enum class BoundaryKind { wall, inflow, outflow, periodic, free_surface, exact };
const char* boundary_kind_name(BoundaryKind k);

enum class InflowProfile { uniform, parabolic, exact };

struct Boundary {
  BoundaryKind kind = BoundaryKind::wall;
  Vec wall_velocity = Vec::Zero();  // wall: tangential velocity of a moving wall (lid)
  bool slip = false;                // wall: free-slip instead of no-slip
  InflowProfile profile = InflowProfile::uniform;
  double inflow_velocity = 0.0;  // inflow: uniform speed, or the peak of the parabola
  // inflow: a speed varying as sin(pi t / T) (the DFG 2D-3 case) when T = sine_half_period > 0
  double sine_half_period = 0.0;
  double inflow_factor(double t) const;
  bool moving() const { return kind == BoundaryKind::wall && wall_velocity.norm() > 0.0; }
};

struct Domain {
  int dim = 2;
  Vec lo = Vec::Zero(), hi = Vec::Ones();
  std::array<Boundary, 6> sides;
  const Boundary& side(Side s) const { return sides[static_cast<int>(s)]; }
  bool periodic(int axis) const { return sides[2 * axis].kind == BoundaryKind::periodic; }
  double length(int axis) const { return hi[axis] - lo[axis]; }
  bool has(BoundaryKind k) const;
  bool contains(const Vec& p, double margin = 0.0) const;
};

struct Body {
  std::string name;
  Vec center = Vec::Zero();
  double radius = 0.0;  // a circle in 2D, a sphere in 3D
};

// The flow a scene starts from; the analytic ones are what the exact solver evaluates.
struct RestState {};
struct TaylorGreenState {   // u = -U cos kx sin ky, v = U sin kx cos ky, decaying
  double velocity = 1.0;    // U
  double wavelength = 1.0;  // 2 pi / k, the box side by default
};
struct GerstnerState {      // Gerstner's deep-water wave, labels b <= 0, surface b = 0
  double wavelength = 1.0;  // 2 pi / k, the box length in x by default
  double steepness = 0.1;   // kA, below 1
};
struct PoiseuilleState {};  // start-up from rest between the bottom and top walls
struct HydrostaticState {
  double depth = 1.0;
};  // rest, filled to this depth above the floor
struct ColumnState {
  Vec lo = Vec::Zero(), hi = Vec::Ones();
};                  // a resting column (dam break)
struct DropState {  // a drop (a sphere in 3D) of the liquid at rest in the fluid above
  Vec center = Vec::Zero();
  double radius = 0.1;
};
struct StandingWaveState {  // at rest below y = level + amplitude cos(2 pi x / wavelength)
  double level = 0.0, amplitude = 0.01, wavelength = 1.0;
};

struct TurbulenceState {         // random-phase vortices (core/analytic/random_vortices.h)
  double energy = 0.5;           // <|u|^2> / 2 (m^2/s^2)
  double peak_wavenumber = 6.0;  // k0 of E(k) ~ k^4 exp(-2 (k/k0)^2) (rad/m)
  unsigned long seed = 1;
};

struct ShearLayerState {       // the doubly periodic shear layer (core/analytic/shear_layer.h)
  double thickness = 80.0;     // rho: the layers' steepness, 1/rho their half-width in box sides
  double perturbation = 0.05;  // delta: the transverse sine's amplitude over U
  double velocity = 1.0;       // U
};

// Brachet's three-dimensional Taylor–Green vortex (core/analytic/taylor_green.h): u = U sin kx cos
// ky cos kz, v = -U cos kx sin ky cos kz, w = 0; no exact solution, it transitions to turbulence.
struct TaylorGreen3DState {
  double velocity = 1.0;    // U
  double wavelength = 1.0;  // 2 pi / k, the box side by default
};

using InitialState = std::variant<RestState, TaylorGreenState, GerstnerState, PoiseuilleState,
                                  HydrostaticState, ColumnState, TurbulenceState, ShearLayerState,
                                  TaylorGreen3DState, StandingWaveState, DropState>;
const char* initial_name(const InitialState& s);

struct TimeControl {
  double end = 1.0;                   // s (time.end, or time.periods times the wave period)
  double cfl = 0.5;                   // the advective Courant number solvers aim at
  std::optional<double> dt;           // a fixed step, checked against the solver's bound
  double energy_growth_limit = 10.0;  // the guard: E(t) > limit * max(E(0), E_floor) is unstable
};

struct OutputControl {
  std::optional<double> interval;  // field output period (s); absent: first and last state only
  std::optional<double>
      checkpoint_interval;  // s of simulated time; absent: at the end and on a signal
  double checkpoint_wall_seconds = 300.0;  // and at least this often in wall time
};

struct Probe {
  std::string name;
  Vec point = Vec::Zero();
};
struct Gauge {
  std::string name;
  double x = 0.0;
};  // free-surface elevation at a station

struct MonitorControl {
  std::optional<double> interval;  // s; absent: every step, at most 2000 rows
  std::vector<Probe> probes;
  std::vector<Gauge> gauges;
  std::vector<std::string> forces;  // body names
  // Maxima and frequencies of the force signals are taken over t >= statistics_from (s), past the
  // start-up transient.
  double statistics_from = 0.0;
  // The final state's kinetic-energy spectrum on an n x n sample grid (spectrum.csv), written by
  // every run of the validation layer; 0: none (validation/spectrum.h).
  int spectrum = 0;
  // Times (s) at which the spectrum is also taken, each landed on exactly by the steps
  // (spectrum_t<T>.csv): the spectra of a decaying flow at its dissipation peak, say.
  std::vector<double> spectrum_times;
};

struct Reference {
  std::string source;
  std::map<std::string, double> values;  // reference value of a metric: errors = |m - ref| / |ref|
  std::optional<std::string> ghia;       // Ghia, Ghia & Shin column: "Re100", "Re400", "Re1000"
  std::optional<std::string>
      dam_break;  // front-position data sets: "koshizuka_oka", "martin_moyce"
  // The velocity and length of force coefficients and Strouhal numbers, c = 2 F / (rho U^2 L):
  // absent, the mean inflow velocity and the diameter of the first body.
  std::optional<double> velocity, length;
};

// A pass/fail criterion on a metric, applied by the report and the validation tests.
// What a check judges (the report shows the kinds apart; validation counts the first two):
// against analytic or published data; one solver against another on the same scene; a solver's own
// constraint (divergence, J, the Cauchy invariant); the run's health (a steady state reached,
// particles kept, two force measurements agreeing); machine-dependent throughput, reported and
// never failing.
enum class CheckKind { reference, cross, residual, health, benchmark };
const char* check_kind_name(CheckKind kind);

struct Check {
  std::string metric;
  std::vector<std::string> solvers;    // the solvers judged (at least one)
  std::vector<int> levels;             // empty: every level run
  std::optional<double> below, above;  // bounds on the metric itself
  std::optional<double> order;         // observed convergence order over the levels, at least this
  CheckKind kind = CheckKind::reference;
  // A cross check: the metric of each solver against this solver's on the same scene (relative
  // difference), or for velocity_difference_l2 the sampled velocity fields compared point by
  // point; at `against_level`, by default the finest level of that solver that was run.
  std::string against;
  std::optional<int> against_level;
  std::string about;
  // A target not met yet (the issue and the measured figure): the check is judged and shown as
  // missed, but a miss does not fail the report. A met open target is shown as met.
  std::string open;
};

struct Resolution {
  std::vector<int> cells;         // cells (grid), label cells or particles per axis
  std::optional<double> spacing;  // alternatively the cell size or particle spacing (m)
  std::optional<double> dt;       // a fixed time step for this level (time convergence)
  std::optional<double> cfl;      // this level's Courant number, overriding time.cfl
};

struct SolverBlock {
  std::vector<Resolution> levels;
  int quick_levels = 1;  // how many levels the quick report and CI run (0: none)
  // How the solver's runs of this scene end: "ok", or "unstable" where the scene documents that
  // the method stops before the end time (a measured result, not a failure).
  std::string expect = "ok";
  Options options;
};

struct Scene {
  std::string name, about;
  std::string file;  // where it was read from ("" when from text)
  std::string text;  // the resolved YAML (overrides applied): checkpoints keep it
  // Set by `parallax run --beyond-bounds` (a sweep mapping where a scheme really breaks), never by
  // the YAML: a Courant number or a fixed step above the solver's bounds is taken, not refused.
  bool beyond_bounds = false;
  Fluid fluid;
  std::optional<Vec> gravity;     // m/s^2
  std::optional<Vec> body_force;  // m/s^2, a uniform acceleration such as a pressure gradient
  Domain domain;
  std::vector<Body> bodies;
  InitialState initial;
  TimeControl time;
  OutputControl output;
  MonitorControl monitor;
  Reference reference;
  std::vector<Check> checks;
  std::vector<SweepSpec> sweeps;  // what `parallax report` maps (its Stability section)
  std::map<std::string, SolverBlock> solvers;

  const SolverBlock* solver(const std::string& name) const;
  const Resolution& level(const std::string& solver, int level) const;  // InputError if absent
  template <class T>
  const T* initial_as() const {
    return std::get_if<T>(&initial);
  }
  std::optional<double> wave_period() const;  // Gerstner: 2 pi / omega, omega^2 = g k
  // Cells per axis of a level: its `cells`, or the box length over its `spacing` (at least
  // `at_least`); 1 on the axes the domain does not have.
  std::array<int, 3> cells(const Resolution& level, int at_least = 1) const;
};

// The option schemas of the solvers a scene may configure, keyed by solver name.
using SolverSchemas = std::map<std::string, OptionSchema>;

// Reads and validates a scene. `overrides` are "dotted.key=value" strings (the --set option),
// applied before validation. Throws InputError with a one-line message naming file, line, column
// and key.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides,
                 const SolverSchemas& schemas);
Scene parse_scene(const std::string& text, const std::string& file_label,
                  const std::vector<std::string>& overrides, const SolverSchemas& schemas);

}  // namespace parallax
