// The run loop: schedules, outputs, the stability guard, checkpoints and restarts, driven with a
// small stateful solver (an oscillator integrated by a two-step scheme, so that a restart must
// carry history).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/run.h"

namespace parallax {
namespace {

// x'' = -omega^2 x by Adams–Bashforth 2 on (x, v); `growth` > 0 makes it blow up on purpose.
class Oscillator : public Solver {
 public:
  explicit Oscillator(double growth = 0.0, bool fail_at_half = false)
      : growth_(growth), fail_at_half_(fail_at_half) {}
  std::string_view name() const override { return "test"; }
  Support supports(const Scene&) const override { return Support::yes(); }
  std::vector<Term> terms(const Scene&) const override { return {{"spring", "x'' = -w^2 x"}}; }
  std::vector<StabilityBound> bounds(const Scene&, const Resolution&) const override {
    return {{"oscillation", 0.01, "0.01 s"}};
  }
  void start(const Scene& scene, const Resolution&) override {
    end_ = scene.time.end;
    x_ = 1.0, v_ = 0.0, t_ = 0.0, fx_ = fv_ = NAN;
  }
  double time() const override { return t_; }
  double stable_dt() const override { return 0.01 * (1.0 + 0.3 * std::sin(7.0 * t_)); }
  void advance(double dt) override {
    if (fail_at_half_ && t_ > 0.5 * end_) throw SolverFailure("the test solve did not converge");
    const double ax = v_, av = -x_ + growth_ * v_;
    const double bx = std::isnan(fx_) ? ax : 1.5 * ax - 0.5 * fx_;
    const double bv = std::isnan(fv_) ? av : 1.5 * av - 0.5 * fv_;
    x_ += dt * bx, v_ += dt * bv, fx_ = ax, fv_ = av, t_ += dt;
  }
  Diagnostics diagnostics() const override {
    return {0.5 * (x_ * x_ + v_ * v_), {{"x", x_}, {"v", v_}}};
  }
  void sample_velocity(std::span<const Vec> p, std::span<Vec> out) const override {
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = Vec(v_, 0, 0);
  }
  ResolutionInfo resolution() const override { return {{1}, 0, 1, 1.0, "cell"}; }
  Metrics metrics() const override { return {{"max_velocity", std::abs(v_)}, {"position", x_}}; }
  void write(Output& out) const override {
    const std::vector<double> xyz = {x_, 0, 0}, v = {v_, 0, 0};
    const FieldView fields[] = {{"velocity", Centering::node, 3, v}};
    out.particles("mass", xyz, fields);
  }
  void save(Checkpoint& c) const override {
    c.write("test/state", std::vector<double>{x_, v_, fx_, fv_, t_});
  }
  void load(const Checkpoint& c) override {
    const auto s = c.array("test/state");
    x_ = s[0], v_ = s[1], fx_ = s[2], fv_ = s[3], t_ = s[4];
  }

 private:
  double growth_;
  bool fail_at_half_;
  double end_ = 1.0, x_ = 1.0, v_ = 0.0, t_ = 0.0, fx_ = NAN, fv_ = NAN;
};

const std::string scene_text = R"(name: oscillator
fluid: {density: 1.0}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
time: {end: 2.0}
output: {interval: 0.25}
monitor: {interval: 0.05, probes: {p: [0.5, 0.5]}}
solvers:
  test: {levels: [{cells: [1, 1]}]}
)";

Scene scene(const std::vector<std::string>& overrides = {}) {
  return parse_scene(scene_text, "oscillator.yaml", overrides, {{"test", {}}});
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("parallax_run_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

RunOptions quiet(const std::filesystem::path& dir) {
  RunOptions o;
  o.out_dir = dir;
  o.progress = o.header = false;
  return o;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RunLoop, WritesTheOutputLayoutAndHitsOutputTimes) {
  const Scene s = scene();
  Oscillator solver;
  const auto dir = fresh_dir("layout");
  const RunResult r = run(s, solver, quiet(dir));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.summary.status, "ok");
  EXPECT_NEAR(r.summary.time, 2.0, 1e-12);
  for (const char* f : {"summary.json", "monitor.csv", "fields.xdmf", "checkpoint.h5"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const Summary back = read_summary(dir / "summary.json");
  EXPECT_EQ(back.solver, "test");
  EXPECT_EQ(back.steps, r.summary.steps);
  EXPECT_NEAR(back.metrics.at("position"), r.summary.metrics.at("position"), 1e-15);
  // 0, 0.25, ..., 2.0: nine outputs, each at its time exactly.
  const std::string xdmf = read_file(dir / "fields.xdmf");
  for (double t = 0.0; t <= 2.0; t += 0.25) {
    std::ostringstream v;
    v << "<Time Value=\"" << t << "\"";
    EXPECT_NE(xdmf.find(v.str()), std::string::npos) << v.str();
  }
  EXPECT_EQ(read_grid(dir / "fields" / "000008.h5", "mass").fields.at("velocity").size(), 3u);
}

TEST(RunLoop, RestartEqualsAnUninterruptedRun) {
  const Scene s = scene();
  Oscillator whole;
  const auto dir_whole = fresh_dir("whole");
  const RunResult a = run(s, whole, quiet(dir_whole));

  const auto dir = fresh_dir("restart");
  RunOptions first = quiet(dir);
  first.stop_after_steps = 77;
  Oscillator part;
  const RunResult stopped = run(s, part, first);
  EXPECT_EQ(stopped.summary.status, "stopped");
  EXPECT_EQ(stopped.exit_code, 0);
  EXPECT_NE(stopped.summary.message.find("stopped after step 77"), std::string::npos);
  EXPECT_NE(stopped.summary.message.find("--restart"), std::string::npos);

  RunOptions second = quiet(dir);
  second.restart = true;
  Oscillator resumed;
  const RunResult b = run(s, resumed, second);
  ASSERT_EQ(b.summary.status, "ok");
  EXPECT_EQ(b.summary.steps, a.summary.steps);
  EXPECT_EQ(b.summary.metrics.at("position"), a.summary.metrics.at("position"));
  EXPECT_EQ(b.summary.metrics.at("max_velocity"), a.summary.metrics.at("max_velocity"));
  EXPECT_EQ(read_file(dir / "monitor.csv"), read_file(dir_whole / "monitor.csv"));
  EXPECT_EQ(read_file(dir / "fields.xdmf"), read_file(dir_whole / "fields.xdmf"));
}

TEST(RunLoop, GuardStopsABlowUpAndKeepsTheLastGoodState) {
  const Scene s = scene({"time.end=60", "output.interval=5", "time.energy_growth_limit=50"});
  Oscillator solver(0.5);
  const auto dir = fresh_dir("guard");
  const RunResult r = run(s, solver, quiet(dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.summary.status, "unstable");
  const std::string& m = r.summary.message;
  EXPECT_NE(m.find("step "), std::string::npos) << m;
  EXPECT_NE(m.find("kinetic energy"), std::string::npos) << m;
  EXPECT_NE(m.find("time.energy_growth_limit"), std::string::npos) << m;
  EXPECT_LT(r.summary.time, 60.0);
  const Checkpoint c = Checkpoint::open(dir / "checkpoint.h5");
  EXPECT_LT(c.number("run/time"), r.summary.time);
  const auto state = c.array("test/state");
  EXPECT_LE(0.5 * (state[0] * state[0] + state[1] * state[1]), 50.0 * 0.5);
}

// output.checkpoint_interval: the checkpoint at t = 0 is the schedule's first event, so the first
// step is a full one (it once had length zero and the Eulerian solver divided by it), and every
// later checkpoint falls on its time.
TEST(RunLoop, CheckpointIntervalTakesNoZeroStep) {
  const Scene s = scene({"output.checkpoint_interval=0.5"});
  Oscillator solver;
  const auto dir = fresh_dir("checkpoint-interval");
  const RunResult r = run(s, solver, quiet(dir));
  ASSERT_EQ(r.summary.status, "ok") << r.summary.message;
  const Checkpoint c = Checkpoint::open(dir / "checkpoint.h5");
  EXPECT_NEAR(c.number("run/time"), 2.0, 1e-12);
  // The schedule's events 0, 0.5, 1, 1.5 and the end, each taken once.
  EXPECT_EQ(c.integer("run/checkpoint_taken"), 5);
  // Every step has positive length: t strictly increases row to row in monitor.csv, and the end
  // is sampled once (the final row was once written twice).
  std::ifstream in(dir / "monitor.csv");
  std::string line;
  std::getline(in, line);
  double previous = -1.0;
  int rows = 0;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(t, previous) << "row " << rows;
    previous = t, ++rows;
  }
  EXPECT_NEAR(previous, 2.0, 1e-12);
  EXPECT_EQ(rows, 41);  // 0, 0.05, ..., 2.0
}

// A solver that fails inside a step: the message names that step and its interval (the loop's time
// is the last completed step's; the solver's own reason may speak of the step's end).
TEST(RunLoop, AStopInsideAStepNamesTheStepAndItsInterval) {
  const Scene s = scene();
  Oscillator solver(0.0, true);
  const RunResult r = run(s, solver, quiet(fresh_dir("failure-interval")));
  EXPECT_EQ(r.summary.status, "failed");
  const std::string& m = r.summary.message;
  EXPECT_NE(
      m.find(fmt::format("step {} (from t = {:.6g} s to ", r.summary.steps + 1, r.summary.time)),
      std::string::npos)
      << m;
  EXPECT_NE(m.find("not completed"), std::string::npos) << m;
}

TEST(RunLoop, SolverFailureEndsTheRunAsFailed) {
  const Scene s = scene();
  Oscillator solver(0.0, true);
  const RunResult r = run(s, solver, quiet(fresh_dir("failure")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.summary.status, "failed");
  EXPECT_NE(r.summary.message.find("did not converge"), std::string::npos);
}

TEST(RunLoop, RefusesAFixedStepAboveTheBound) {
  const Scene s = scene({"time.dt=0.5"});
  Oscillator solver;
  try {
    run(s, solver, quiet(fresh_dir("dt")));
    FAIL() << "accepted dt above the stable step";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dt = 0.5 s exceeds"), std::string::npos) << m;
    EXPECT_NE(m.find("oscillation"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace parallax
