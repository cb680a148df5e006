// The values of a sweep's axes, its points in order, and the edges read from a map (issue 24).
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/sweep_spec.h"
#include "validation/registry.h"
#include "validation/sweep.h"

namespace parallax {
namespace {

TEST(SweepSpec, ListsRangesAndLogRanges) {
  EXPECT_EQ(sweep_values("0.1,0.2,abc", "w"), (std::vector<std::string>{"0.1", "0.2", "abc"}));
  EXPECT_EQ(sweep_values("0:1:5", "w"),
            (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
  EXPECT_EQ(sweep_values("1:1000:4:log", "w"),
            (std::vector<std::string>{"1", "10", "100", "1000"}));
  EXPECT_THROW(sweep_values("0:1", "w"), InputError);
  EXPECT_THROW(sweep_values("0:1:1", "w"), InputError);
  EXPECT_THROW(sweep_values("0:1:4:lin", "w"), InputError);
  EXPECT_THROW(sweep_values("0:1:4:log", "w"), InputError);
  EXPECT_THROW(sweep_values("a:1:4", "w"), InputError);
  EXPECT_THROW(sweep_values("1,,2", "w"), InputError);
  const SweepAxis a = parse_sweep_axis("time.cfl=0.5,1");
  EXPECT_EQ(a.key, "time.cfl");
  EXPECT_EQ(a.values.size(), 2u);
  EXPECT_THROW(parse_sweep_axis("time.cfl"), InputError);
  EXPECT_THROW(parse_sweep_axis("=1,2"), InputError);
}

TEST(SweepSpec, PointsVaryTheFirstAxisFastest) {
  const auto p = sweep_points({{"a", {"1", "2", "3"}}, {"b", {"x", "y"}}});
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], (std::vector<std::string>{"1", "x"}));
  EXPECT_EQ(p[2], (std::vector<std::string>{"3", "x"}));
  EXPECT_EQ(p[3], (std::vector<std::string>{"1", "y"}));
  EXPECT_EQ(p[5], (std::vector<std::string>{"3", "y"}));
}

TEST(SweepSpec, EdgesAreTheLastOkAndTheFirstNotOkAlongTheFirstAxis) {
  SweepSpec spec;
  spec.axes = {{"time.dt", {"0.1", "0.2", "0.4", "0.8"}}, {"re", {"10", "100"}}};
  std::vector<SweepPoint> points;
  const char* status[] = {"ok", "ok", "unstable", "ok", "ok", "unstable", "unstable", "ok"};
  const bool within[] = {true, true, false, false, true, false, false, false};
  const auto all = sweep_points(spec.axes);
  for (std::size_t k = 0; k < all.size(); ++k) {
    SweepPoint p;
    p.values = all[k];
    p.status = status[k];
    p.within_bounds = within[k];
    points.push_back(p);
  }
  const auto edges = sweep_edges(spec, points);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].row, "10");
  EXPECT_DOUBLE_EQ(*edges[0].last_ok, 0.2);       // the ok point after the first unstable one does
  EXPECT_DOUBLE_EQ(*edges[0].first_not_ok, 0.4);  // not move the edge
  EXPECT_DOUBLE_EQ(*edges[0].last_within_bounds, 0.2);
  EXPECT_DOUBLE_EQ(*edges[1].last_ok, 0.1);
  EXPECT_DOUBLE_EQ(*edges[1].first_not_ok, 0.2);
  EXPECT_DOUBLE_EQ(*edges[1].first_beyond_bounds, 0.2);
}

const char* kScene = R"(name: tiny
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
initial:
  taylor_green: {velocity: 1.0}
time: {end: 0.1}
solvers:
  eulerian:
    levels: [{cells: [16, 16]}]
)";

TEST(SweepSpec, ScenesListTheirSweeps) {
  const std::string text = std::string(kScene) + R"(sweeps:
  - name: dt-re
    solver: eulerian
    level: 0
    vary: {time.dt: "0.01:0.04:3:log", fluid.viscosity: [1.0e-2, 1.0e-3]}
    set: {time.end: 0.5}
    beyond_bounds: true
    time_limit: 60
    about: a map
)";
  const Scene scene = parse_scene(text, "tiny.yaml", {}, solver_schemas());
  ASSERT_EQ(scene.sweeps.size(), 1u);
  const SweepSpec& w = scene.sweeps[0];
  EXPECT_EQ(w.name, "dt-re");
  EXPECT_EQ(w.solver, "eulerian");
  ASSERT_EQ(w.axes.size(), 2u);
  EXPECT_EQ(w.axes[0].key, "time.dt");  // in the order written: the map's horizontal axis
  EXPECT_EQ(w.axes[0].values, (std::vector<std::string>{"0.01", "0.02", "0.04"}));
  EXPECT_EQ(w.axes[1].values, (std::vector<std::string>{"1.0e-2", "1.0e-3"}));
  EXPECT_EQ(w.set, (std::vector<std::string>{"time.end=0.5"}));
  EXPECT_TRUE(w.beyond_bounds);
  EXPECT_DOUBLE_EQ(w.time_limit, 60.0);
  EXPECT_EQ(w.about, "a map");
  // Mistakes name the key.
  for (const auto& [bad, word] : std::vector<std::pair<std::string, std::string>>{
           {"  - {name: a, solver: eulerian, vary: {time.dt: '1:2'}}\n", "START:STOP:N"},
           {"  - {name: a, solver: eulerien, vary: {time.dt: [1]}}\n", "eulerian"},
           {"  - {name: a, solver: eulerian, vary: {}}\n", "one key or two"},
           {"  - {name: a, solver: eulerian, vary: {a: [1], b: [1], c: [1]}}\n", "one key or two"},
           {"  - {name: a, solver: eulerian, vary: {time.dt: [1]}, colour: red}\n", "colour"},
           {"  - {name: a, solver: eulerian, vary: {time.dt: [1]}}\n  - {name: a, solver: "
            "eulerian, vary: {time.dt: [1]}}\n",
            "listed above"}}) {
    try {
      parse_scene(std::string(kScene) + "sweeps:\n" + bad, "tiny.yaml", {}, solver_schemas());
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace parallax
