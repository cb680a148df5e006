// parallax sweep (issue 24) as a user runs it: a two-key map on a small scene whose points end ok,
// unstable (a step far above the bound, with --beyond-bounds) and refused (an impossible value,
// and the same step without --beyond-bounds), no NaN in any field the sweep kept, and a sweep
// killed after its first point continuing without running that point again.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <cmath>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/io/h5.h"
#include "tests/app/shell.h"
#include "validation/sweep.h"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using app_testing::parallax;
using app_testing::Result;
using app_testing::scene;
using app_testing::shell;

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / fmt::format("parallax_sweep_{}_{}", name, getpid());
  fs::remove_all(dir);
  return dir;
}

// sweep.csv as rows of column -> cell (the cells hold no quoted commas in these sweeps but the
// reason, which is read back through the point records instead).
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// The lid-driven cavity at 64^2: dt = 0.05 s is a Courant number of 3.2, where AB2's worst mode
// grows by |G| = 2.2 a step; the energy guard stops it at t = 3 s.
const std::string kMap = fmt::format(
    "sweep {} --solver eulerian --vary time.dt=0.005,0.05 --vary fluid.viscosity=0.01,-1 "
    "--set time.end=3.5 --set output.interval=1 --set monitor.interval=0.05",
    scene("cavity-re100"));

TEST(Sweep, MapsOkUnstableAndRefusedPointsAndResumesAfterAKill) {
  const fs::path out = fresh_dir("map");
  // The first invocation is killed (SIGKILL, with its run) once its first point is recorded.
  const std::string start =
      fmt::format("setsid {} {} --beyond-bounds --out {} > {}.log 2>&1 & echo $!", PARALLAX_BINARY,
                  kMap, out.string(), out.string());
  const Result launched = shell(start);
  ASSERT_EQ(launched.code, 0) << launched.output;
  const int pid = std::stoi(launched.output);
  const auto first = out / "points" / "p0000" / "point.json";
  for (int i = 0; i < 600 && !fs::exists(first); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  shell(fmt::format("kill -KILL -- -{}", pid));
  ASSERT_TRUE(fs::exists(first)) << "the first point never finished";
  const auto first_written = fs::last_write_time(first);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  const Result r = parallax(fmt::format("{} --beyond-bounds --out {}", kMap, out.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("from an earlier run"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(first), first_written) << "point 0 ran again";
  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  std::map<std::string, std::string> status;  // "dt nu" -> status
  for (const auto& row : rows) {
    status[row.at("time.dt") + " " + row.at("fluid.viscosity")] = row.at("status");
    EXPECT_FALSE(row.at("status") == "failed") << row.at("reason");
    if (row.at("status") != "ok") {
      EXPECT_FALSE(row.at("reason").empty());
    }
  }
  EXPECT_EQ(status["0.005 0.01"], "ok");
  EXPECT_EQ(status["0.05 0.01"], "unstable");
  EXPECT_EQ(status["0.005 -1"], "refused");
  EXPECT_EQ(status["0.05 -1"], "refused");
  for (const auto& row : rows) {
    if (row.at("status") == "refused") {
      EXPECT_NE(row.at("reason").find("fluid.viscosity"), std::string::npos) << row.at("reason");
    }
    if (row.at("status") == "ok") {
      EXPECT_NE(row.at("metric:kinetic_energy"), "");
    }
    if (row.at("fluid.viscosity") == "0.01") {
      // The refusal follows the recorded stable step: a point is within bounds when its step is.
      const double dt = std::stod(row.at("time.dt")), stable = std::stod(row.at("stable_dt_s"));
      ASSERT_TRUE(std::isfinite(stable)) << row.at("stable_dt_s");
      EXPECT_EQ(row.at("within_bounds"), dt <= stable ? "1" : "0") << dt << " " << stable;
    }
    if (row.at("time.dt") == "0.05" && row.at("status") == "unstable") {
      EXPECT_LT(std::stod(row.at("time_s")), 3.5);
      // The step lies beyond the solver's bounds, all of which are recorded.
      EXPECT_EQ(row.at("within_bounds"), "0");
      EXPECT_LT(std::stod(row.at("dt_bound_s")), 0.05);
      EXPECT_NE(row.at("bound:AB2/CN von Neumann"), "");
    }
  }
  // The run that blew up left its fields; none holds a NaN or an Inf.
  const auto unstable_run = out / "points" / "p0001" / "run";
  ASSERT_TRUE(fs::exists(unstable_run / "fields")) << unstable_run;
  EXPECT_EQ(first_nonfinite_field(unstable_run), "");
  if (fs::exists(out / "stability_map.png")) SUCCEED();

  // The same directory with other values is another sweep: refused without --force.
  const Result other =
      parallax(fmt::format("{} --out {} --no-figures", kMap, out.string()));  // no --beyond-bounds
  EXPECT_EQ(other.code, 1) << other.output;
  EXPECT_NE(other.output.find("holds a different sweep"), std::string::npos) << other.output;
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
}

TEST(Sweep, WithoutBeyondBoundsAStepAboveTheBoundIsRefused) {
  const fs::path out = fresh_dir("bounded");
  const Result r = parallax(
      fmt::format("sweep {} --solver eulerian --vary time.dt=0.004,0.3 --set time.end=0.02 "
                  "--out {}",
                  scene("taylor-green-2d"), out.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "ok");
  EXPECT_EQ(rows[1].at("status"), "refused");
  EXPECT_NE(rows[1].at("reason").find("exceeds the eulerian solver's stable step"),
            std::string::npos)
      << rows[1].at("reason");
  // One key: each metric against the value (when matplotlib is there, as install-deps makes it).
  EXPECT_TRUE(fs::exists(out / "metrics.png")) << r.output;
  fs::remove_all(out);
}

TEST(Sweep, BadAxesAreRefusedBeforeAnythingRuns) {
  const fs::path out = fresh_dir("bad");
  const Result misspelt =
      parallax(fmt::format("sweep {} --solver eulerian --vary time.dtt=0.1,0.2 --out {}",
                           scene("taylor-green-2d"), out.string()));
  EXPECT_EQ(misspelt.code, 1) << misspelt.output;
  EXPECT_NE(misspelt.output.find("time.dtt"), std::string::npos) << misspelt.output;
  const Result range =
      parallax(fmt::format("sweep {} --solver eulerian --vary time.dt=0.1:0.2 --out {}",
                           scene("taylor-green-2d"), out.string()));
  EXPECT_EQ(range.code, 1) << range.output;
  EXPECT_NE(range.output.find("START:STOP:N"), std::string::npos) << range.output;
  EXPECT_FALSE(fs::exists(out / "points"));
  fs::remove_all(out);
}

// A scene's sweeps run in the full report, which shows them in its Stability section (the edge
// table and the map), and are listed as not run in the quick one; a saved report read with --from
// shows the same points.
TEST(Sweep, TheReportRunsTheScenesSweeps) {
  const fs::path dir = fresh_dir("report");
  fs::create_directories(dir);
  const fs::path file = dir / "tiny-sweep.yaml";
  std::ofstream(file) << R"(name: tiny-sweep
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: wall
  right: wall
  bottom: wall
  top: {wall: {velocity: [1.0, 0.0]}}
time: {end: 6}
output: {interval: 2}
solvers:
  eulerian:
    levels: [{cells: [32, 32]}]
checks:
  - {metric: divergence_max, solver: eulerian, kind: residual, below: 1.0e-10, about: a residual}
sweeps:
  - name: dt-nu
    solver: eulerian
    vary: {time.dt: [0.01, 0.1], fluid.viscosity: [0.01, 0.001]}
    beyond_bounds: true
    about: the lid-driven cavity at 32^2
)";
  const Result quick = parallax(fmt::format("report --quick --scenes {} --out {} --no-figures",
                                            file.string(), (dir / "quick").string()));
  ASSERT_EQ(quick.code, 0) << quick.output;
  const auto read = [](const fs::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(read(dir / "quick" / "index.html").find("Not run: sweeps run in the full report"),
            std::string::npos);
  const Result full =
      parallax(fmt::format("report --scenes {} --out {}", file.string(), (dir / "full").string()));
  ASSERT_EQ(full.code, 0) << full.output;
  const std::string page = read(dir / "full" / "index.html");
  EXPECT_NE(page.find("<h2 id=\"stability\">Stability</h2>"), std::string::npos);
  EXPECT_NE(page.find("4 points: "), std::string::npos) << page;
  EXPECT_NE(page.find("tiny-sweep_dt-nu_stability_map.png"), std::string::npos) << page;
  EXPECT_TRUE(fs::exists(dir / "full" / "tiny-sweep_dt-nu_stability_map.png"));
  const auto points = read_sweep_points(dir / "full" / "sweeps" / "tiny-sweep" / "dt-nu");
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].status, "ok");
  EXPECT_EQ(points[1].status, "unstable") << points[1].reason;  // a Courant number of 6.4
  const Result again =
      parallax(fmt::format("report --scenes {} --from {} --out {} --no-figures", file.string(),
                           (dir / "full").string(), (dir / "again").string()));
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(read(dir / "again" / "index.html").find("4 points: "), std::string::npos);
  fs::remove_all(dir);
}

TEST(Sweep, NonFiniteFieldValuesAreFound) {
  const fs::path dir = fresh_dir("nan");
  fs::create_directories(dir / "fields");
  {
    H5File f(dir / "fields" / "000000.h5", H5File::Mode::create);
    const std::vector<double> values{1.0, 2.0, NAN, 4.0};
    f.write_whole("grid/velocity", values);
  }
  const std::string found = first_nonfinite_field(dir);
  EXPECT_NE(found.find("000000.h5"), std::string::npos) << found;
  EXPECT_NE(found.find("velocity[2]"), std::string::npos) << found;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace parallax
