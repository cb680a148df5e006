// Scene parsing: the shipped scenes load; malformed ones fail with one clear line each, never a
// crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.h"
#include "core/scene.h"

namespace parallax {
namespace {

const SolverSchemas schemas = {
    {"exact", {}},
    {"eulerian",
     {{"scheme", OptionKind::choice, std::string("ab2cn"), "time scheme", {"ab2cn", "rk3"}},
      {"tolerance", OptionKind::number, 1e-10, "Poisson tolerance", {}, 0.0, 1.0}}}};

// A valid lid-driven cavity; the malformed cases edit it.
const std::string cavity = R"(name: cavity
fluid:
  density: 1.0
  viscosity: 0.01
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: wall
  right: wall
  bottom: wall
  top: {wall: {velocity: [1.0, 0.0]}}
bodies: [{name: cylinder, circle: {center: [0.5, 0.5], radius: 0.1}}]
time: {end: 1.0}
monitor: {probes: {centre: [0.5, 0.25]}, forces: [cylinder]}
solvers:
  eulerian: {scheme: rk3, levels: [{cells: [16, 16]}, {cells: [32, 32], dt: 0.01}]}
)";

const std::string wave = R"(name: wave
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, -1.0], [1.0, 0.0]]
  left: periodic
  right: periodic
  bottom: exact
  top: free_surface
initial: {gerstner: {steepness: 0.3}}
time: {periods: 2}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test case: '" + from + "' not in the scene");
  return text.replace(at, from.size(), to);
}

Scene parse(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return parse_scene(text, "cylinder.yaml", overrides, schemas);
}

TEST(Scene, CavityParses) {
  const Scene s = parse(cavity);
  EXPECT_EQ(s.name, "cavity");
  EXPECT_EQ(s.domain.dim, 2);
  EXPECT_TRUE(s.fluid.viscous());
  EXPECT_NEAR(*s.fluid.viscosity, 0.01, 1e-15);
  EXPECT_TRUE(s.domain.side(Side::top).moving());
  EXPECT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.monitor.probes.size(), 1u);
  ASSERT_NE(s.solver("eulerian"), nullptr);
  EXPECT_EQ(s.solver("eulerian")->options.text("scheme"), "rk3");
  EXPECT_NEAR(s.solver("eulerian")->options.number("tolerance"), 1e-10, 1e-25);  // the default
  EXPECT_EQ(s.level("eulerian", 1).cells, (std::vector<int>{32, 32}));
  EXPECT_NEAR(*s.level("eulerian", 1).dt, 0.01, 1e-15);
  EXPECT_TRUE(std::holds_alternative<RestState>(s.initial));
}

TEST(Scene, WavePeriodsBecomeEndTime) {
  const Scene s = parse(wave);
  const auto* g = s.initial_as<GerstnerState>();
  ASSERT_NE(g, nullptr);
  EXPECT_NEAR(g->steepness, 0.3, 1e-15);
  EXPECT_NEAR(g->wavelength, 1.0, 1e-15);
  const double period = 2.0 * M_PI / std::sqrt(9.81 * 2.0 * M_PI);
  EXPECT_NEAR(s.time.end, 2.0 * period, 1e-12);
  EXPECT_EQ(s.domain.side(Side::top).kind, BoundaryKind::free_surface);
}

TEST(Scene, OverridesApplyWithValidation) {
  const Scene s = parse(cavity, {"fluid.viscosity=5e-4", "solvers.eulerian.levels.0.cells=[8, 8]",
                                 "domain.box=[[0, 0], [2, 1]]"});
  EXPECT_NEAR(*s.fluid.viscosity, 5e-4, 1e-18);
  EXPECT_EQ(s.level("eulerian", 0).cells, (std::vector<int>{8, 8}));
  EXPECT_NEAR(s.domain.hi[0], 2.0, 1e-15);
  // The resolved text keeps the override, so a checkpoint restarts the same scene.
  EXPECT_NEAR(*parse(s.text).fluid.viscosity, 5e-4, 1e-18);
}

TEST(Scene, ShippedScenesLoad) {
  const auto dir = std::filesystem::path(PARALLAX_SOURCE_DIR) / "validation" / "cases";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    // The shipped scenes may configure every solver: accept any option there.
    EXPECT_NO_THROW({
      try {
        load_scene(entry.path(), {}, {});
      } catch (const InputError& e) {
        const std::string what = e.what();
        // Solver blocks are validated against the real schemas in test_validation.
        if (what.find("unknown solver") == std::string::npos) throw;
      }
    });
    ++count;
  }
  EXPECT_GE(count, 8);
}

struct Malformed {
  const char* label;
  std::string text;
  std::vector<std::string> overrides;
  std::string expected;  // the message must contain this
};

std::vector<Malformed> malformed_cases() {
  const std::string c = cavity, w = wave;
  return {
      {"typo",
       replace(c, "  viscosity: 0.01", "  viscosty: 0.01"),
       {},
       "cylinder.yaml:4:3: unknown key 'viscosty' in 'fluid' (did you mean 'viscosity'?)"},
      {"negative density",
       replace(c, "density: 1.0", "density: -1.0"),
       {},
       "cylinder.yaml:3:12: 'fluid.density' must be positive, not -1.0"},
      {"negative viscosity",
       replace(c, "viscosity: 0.01", "viscosity: -0.01"),
       {},
       "'fluid.viscosity' must not be negative"},
      {"wrong type",
       replace(c, "density: 1.0", "density: water"),
       {},
       "'fluid.density' must be a number, not 'water'"},
      {"missing density",
       replace(c, "  density: 1.0\n", ""),
       {},
       "missing key 'density' in 'fluid'"},
      {"inverted box",
       replace(c, "[[0.0, 0.0], [1.0, 1.0]]", "[[1.0, 0.0], [0.0, 1.0]]"),
       {},
       "'domain.box' is inverted along x"},
      {"one corner",
       replace(c, "[[0.0, 0.0], [1.0, 1.0]]", "[[0.0, 0.0]]"),
       {},
       "'domain.box' is [[lower corner], [upper corner]]"},
      {"missing side",
       replace(c, "  bottom: wall\n", ""),
       {},
       "missing boundary side 'bottom' in 'domain'"},
      {"2D front side",
       replace(c, "  bottom: wall\n", "  bottom: wall\n  front: wall\n"),
       {},
       "a 2D domain has no 'front' side"},
      {"unknown boundary",
       replace(c, "left: wall", "left: wal"),
       {},
       "unknown boundary kind 'wal' in 'domain.left' (did you mean 'wall'?)"},
      {"unpaired periodic",
       replace(c, "left: wall", "left: periodic"),
       {},
       "'left' is periodic, so 'right' must be periodic too"},
      {"normal wall velocity",
       replace(c, "velocity: [1.0, 0.0]", "velocity: [1.0, 0.5]"),
       {},
       "the y-component of the top wall's velocity must be 0"},
      {"moving slip wall",
       replace(c, "{wall: {velocity: [1.0, 0.0]}}", "{wall: {velocity: [1.0, 0.0], slip: true}}"),
       {},
       "a free-slip wall (slip: true) cannot also move"},
      {"not a boolean",
       replace(c, "{wall: {velocity: [1.0, 0.0]}}", "{wall: {slip: perhaps}}"),
       {},
       "'domain.top.wall.slip' must be true or false, not 'perhaps'"},
      {"body outside",
       replace(c, "center: [0.5, 0.5]", "center: [0.95, 0.5]"),
       {},
       "body 'cylinder' (centre 0.95, 0.5, radius 0.1) does not lie inside the domain"},
      {"duplicate body",
       replace(c, "bodies: [{name: cylinder,",
               "bodies: [{name: cylinder, circle: {center: [0.2, 0.2], radius: 0.1}}, "
               "{name: cylinder,"),
       {},
       "two bodies are named 'cylinder'"},
      {"probe outside",
       replace(c, "centre: [0.5, 0.25]", "centre: [1.5, 0.25]"),
       {},
       "probe 'centre' lies outside the domain"},
      {"forces on nothing",
       replace(c, "forces: [cylinder]", "forces: [cylindre]"),
       {},
       "forces on 'cylindre': there is no body of that name (did you mean 'cylinder'?)"},
      {"missing name", replace(c, "name: cavity\n", ""), {}, "missing key 'name'"},
      {"top-level typo",
       replace(c, "fluid:\n", "fluids:\n"),
       {},
       "unknown key 'fluids' in the scene (did you mean 'fluid'?)"},
      {"unknown solver",
       replace(c, "  eulerian: {", "  eulerain: {"),
       {},
       "unknown solver 'eulerain' (did you mean 'eulerian'?)"},
      {"unknown option",
       replace(c, "scheme: rk3", "shceme: rk3"),
       {},
       "unknown key 'shceme' in 'solvers.eulerian' (did you mean 'scheme'?)"},
      {"bad choice",
       replace(c, "scheme: rk3", "scheme: rk4"),
       {},
       "'solvers.eulerian.scheme' is 'rk4', which is not one of 'ab2cn', 'rk3' (did you mean "
       "'rk3'?)"},
      {"option out of range",
       replace(c, "scheme: rk3", "tolerance: 2.0"),
       {},
       "'solvers.eulerian.tolerance' = 2 is out of range [0, 1]"},
      {"cells and spacing",
       replace(c, "{cells: [16, 16]}", "{cells: [16, 16], spacing: 0.1}"),
       {},
       "a level gives either 'cells' (per axis) or 'spacing'"},
      {"cells per axis",
       replace(c, "{cells: [16, 16]}", "{cells: [16]}"),
       {},
       "'solvers.eulerian.levels.0.cells' needs 2 counts, one per axis"},
      {"end and periods",
       replace(w, "time: {periods: 2}", "time: {periods: 2, end: 3.0}"),
       {},
       "give 'time.end' or 'time.periods', not both"},
      {"no end",
       replace(c, "time: {end: 1.0}", "time: {cfl: 0.5}"),
       {},
       "missing key 'end' in 'time' (or 'periods' for a wave)"},
      {"periods without a wave",
       replace(c, "time: {end: 1.0}", "time: {periods: 1}"),
       {},
       "'time.periods' needs a wave"},
      {"past the cusp",
       replace(w, "steepness: 0.3", "steepness: 1.2"),
       {},
       "steepness kA = 1.2 is at or past the cusp"},
      {"wave without gravity",
       replace(w, "gravity: [0.0, -9.81]\n", ""),
       {},
       "'time.periods' needs a wave"},
      {"wave, gravity sideways",
       replace(w, "gravity: [0.0, -9.81]", "gravity: [9.81, 0.0]"),
       {},
       "a Gerstner wave needs gravity along -y"},
      {"zero gravity",
       replace(w, "gravity: [0.0, -9.81]", "gravity: [0.0, 0.0]"),
       {},
       "'gravity' is zero; leave the key out instead"},
      {"gravity components",
       replace(w, "gravity: [0.0, -9.81]", "gravity: [0.0, -9.81, 0.0]"),
       {},
       "'gravity' must have 2 components (the domain is 2D), not 3"},
      {"wavelength does not tile",
       replace(w, "steepness: 0.3}", "steepness: 0.3, wavelength: 0.3}"),
       {},
       "wavelength 0.3 does not tile the box"},
      {"vortex on walls",
       replace(c, "time: {end", "initial: {taylor_green: {velocity: 1.0}}\ntime: {end"),
       {},
       "a Taylor–Green vortex needs a box periodic along x"},
      {"exact side without solution",
       replace(c, "left: wall", "left: exact"),
       {},
       "an exact boundary needs an initial state with an exact solution"},
      {"poiseuille undriven",
       replace(
           replace(replace(c, "left: wall", "left: periodic"), "right: wall", "right: periodic"),
           "time: {end", "initial: poiseuille\ntime: {end"),
       {},
       "Poiseuille flow is driven by a 'body_force' along x"},
      {"too deep",
       replace(w, "initial: {gerstner: {steepness: 0.3}}", "initial: {hydrostatic: {depth: 2.0}}"),
       {},
       "depth 2 exceeds the box height 1"},
      {"unknown metric",
       c + "checks: [{metric: drag_coeficient, below: 1.0}]\n",
       {},
       "unknown metric 'drag_coeficient' (did you mean 'drag_coefficient'?)"},
      {"check without bound",
       c + "checks: [{metric: drag_coefficient, solver: eulerian}]\n",
       {},
       "a check needs 'below', 'above' or 'order'"},
      {"check without solver",
       c + "checks: [{metric: drag_coefficient, below: 1}]\n",
       {},
       "a check names the solver it judges ('solver' or 'solvers')"},
      {"check names a missing level",
       c + "checks: [{metric: drag_coefficient, solver: eulerian, "
           "level: 5, below: 1}]\n",
       {},
       "the check names level 5 of 'eulerian', which has 2 levels"},
      {"invalid YAML", "name: [unclosed\n", {}, "cylinder.yaml:2:1: not valid YAML"},
      {"not a map", "- just\n- a list\n", {}, "a scene is a YAML map"},
      {"override negative",
       c,
       {"fluid.viscosity=-1"},
       "--set fluid.viscosity=-1: 'fluid.viscosity' must not be negative, not -1"},
      {"override typo",
       c,
       {"fluid.viscosty=1"},
       "--set fluid.viscosty=1: unknown key 'viscosty' in 'fluid' (did you mean 'viscosity'?)"},
      {"override without value", c, {"fluid.viscosity"}, "an override is written key.path=value"},
      {"override past a list",
       c,
       {"solvers.eulerian.levels.7.cells=[4, 4]"},
       "index 7 is past the end of a list of 2"},
      {"override into a value", c, {"time.end.x=1"}, "'time.end' is a value, not a map"},
      {"statistics after the end",
       c,
       {"monitor.statistics_from=2"},
       "'monitor.statistics_from' (2 s) must come before the end of the run (1 s)"},
      {"negative reference velocity",
       c + "reference: {velocity: -1.0}\n",
       {},
       "'reference.velocity' must be positive, not -1.0"},
      {"negative sine half period",
       replace(c, "  left: wall", "  left: {inflow: {velocity: 1.0, sine_half_period: -8}}"),
       {},
       "must be positive, not -8"},
  };
}

TEST(Scene, MalformedScenesFailWithOneClearLine) {
  const auto cases = malformed_cases();
  EXPECT_GE(cases.size(), 20u);
  for (const auto& m : cases) {
    SCOPED_TRACE(m.label);
    try {
      parse(m.text, m.overrides);
      ADD_FAILURE() << "accepted a malformed scene";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(m.expected), std::string::npos) << "message: " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    }
  }
}

// A key given twice is an error naming both places, at the top level, nested in a map, inside a
// list's item, and in an override's value: yaml-cpp keeps both and a read would take the first.
TEST(Scene, DuplicateKeysNameBothLines) {
  struct Case {
    std::string label, text;
    std::vector<std::string> overrides;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"top level",
       cavity + "time: {end: 2.0}\n",
       {},
       "cylinder.yaml:16:1: duplicate key 'time' (first given at cylinder.yaml:12:1)"},
      {"nested",
       replace(cavity, "  viscosity: 0.01\n", "  viscosity: 0.01\n  viscosity: 0.02\n"),
       {},
       "cylinder.yaml:5:3: duplicate key 'fluid.viscosity' (first given at cylinder.yaml:4:3)"},
      {"in a flow map",
       replace(cavity, "time: {end: 1.0}", "time: {end: 1.0, end: 3.0}"),
       {},
       "cylinder.yaml:12:18: duplicate key 'time.end' (first given at cylinder.yaml:12:8)"},
      {"in a list item",
       replace(cavity, "{cells: [16, 16]}", "{cells: [16, 16], cells: [8, 8]}"),
       {},
       "duplicate key 'solvers.eulerian.levels.0.cells' (first given at cylinder.yaml:15:"},
      {"in an override",
       cavity,
       {"fluid={density: 1.0, density: 2.0}"},
       "--set fluid={density: 1.0, density: 2.0}:1:16: duplicate key 'fluid.density' (first "
       "given at --set fluid={density: 1.0, density: 2.0}:1:2)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.label);
    try {
      parse(c.text, c.overrides);
      ADD_FAILURE() << "accepted a duplicate key";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.expected), std::string::npos) << "message: " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    }
  }
  // The same key in two different maps is no duplicate.
  EXPECT_NO_THROW(parse(cavity + "reference: {velocity: 1.0}\n"));
}

TEST(Scene, MissingFileNamesIt) {
  try {
    load_scene("/nonexistent/scene.yaml", {}, schemas);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml: no such scene file"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace parallax
