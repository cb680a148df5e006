// Every key docs/scenes.md documents is set by at least one small run of the parallax binary, and
// that run ends as the key implies (ok, unstable, or refused with a message), with the key's effect
// checked where it is cheap to see (output times, monitor rows, checkpoints, metrics). The keys are
// read from the document itself: the annotated YAML block, the tables of boundary sides and initial
// states, and a short list of keys the prose names (each checked to be in the text), so that a key
// documented later and set by no run here fails this test, naming the key.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "core/checkpoint.h"
#include "core/summary.h"
#include "core/yaml_reader.h"
#include "tests/app/shell.h"

namespace parallax {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- Key paths -------------------------------------------------------------------------------
//
// A key is its dotted path from the scene's root. Lists of maps add no index (bodies.name,
// checks.metric, solvers.<solver>.levels.cells); a boundary kind or an initial state written as a
// plain word is a key like the map form's (domain.left.wall, initial.rest); the maps whose keys
// are the user's names (probes, gauges, reference values) end the path. A side's keys are also
// also given with the side as <side> (the tables' keys hold for every side); a solver block's own
// keys (levels, quick_levels, expect) are given with the solver as <solver> only, for they hold for
// every solver, and its options keep the solver's name.

const std::set<std::string> side_names = {"left", "right", "bottom", "top", "back", "front"};
const std::set<std::string> named_maps = {"monitor.probes", "monitor.gauges", "reference.values"};
const std::set<std::string> block_keys = {"levels", "quick_levels", "expect"};

std::string join(const std::vector<std::string>& parts) {
  return fmt::format("{}", fmt::join(parts, "."));
}

void add_path(std::set<std::string>& out, const std::vector<std::string>& parts) {
  if (parts.size() >= 2 && parts[0] == "solvers" &&
      (parts.size() == 2 || block_keys.count(parts[2]))) {
    auto generic = parts;
    generic[1] = "<solver>";
    out.insert(join(generic));
    return;
  }
  out.insert(join(parts));
  if (parts.size() >= 2 && parts[0] == "domain" && side_names.count(parts[1])) {
    auto generic = parts;
    generic[1] = "<side>";
    out.insert(join(generic));
  }
}

void collect(const YAML::Node& node, std::vector<std::string>& path, std::set<std::string>& out) {
  if (!path.empty()) add_path(out, path);
  if (named_maps.count(join(path))) return;
  const bool kind_word = path == std::vector<std::string>{"initial"} ||
                         (path.size() == 2 && path[0] == "domain" && side_names.count(path[1]));
  if (node.IsScalar() && kind_word) {
    path.push_back(node.as<std::string>());
    add_path(out, path);
    path.pop_back();
  } else if (node.IsMap()) {
    for (const auto& entry : node) {
      path.push_back(entry.first.as<std::string>());
      collect(entry.second, path, out);
      path.pop_back();
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) {
      if (item.IsMap()) {
        for (const auto& entry : item) {
          path.push_back(entry.first.as<std::string>());
          collect(entry.second, path, out);
          path.pop_back();
        }
      }
    }
  }
}

std::set<std::string> key_paths(const YAML::Node& root) {
  std::set<std::string> out;
  std::vector<std::string> path;
  collect(root, path, out);
  return out;
}

// ---- The keys the document lists ----------------------------------------------------------------

// The first ```yaml block of the document.
std::string yaml_block(const std::string& doc) {
  const auto start = doc.find("```yaml\n");
  if (start == std::string::npos) return "";
  const auto begin = start + 8;
  const auto end = doc.find("\n```", begin);
  return end == std::string::npos ? "" : doc.substr(begin, end - begin + 1);
}

// The rows of the first table after `heading`: the first column's word in backticks, and the keys
// the second column names (each backticked span's leading word; "—" names none).
std::map<std::string, std::vector<std::string>> table_after(const std::string& doc,
                                                            const std::string& heading) {
  std::map<std::string, std::vector<std::string>> rows;
  const auto at = doc.find("\n" + heading + "\n");
  if (at == std::string::npos) return rows;
  std::istringstream in(doc.substr(at + heading.size() + 2));
  bool inside = false;
  const std::regex row(R"(^\| `([a-z_]+)` \|([^|]*)\|)");
  const std::regex span(R"(`([a-z_]+)[^`]*`)");
  for (std::string line; std::getline(in, line);) {
    for (std::size_t at = line.find("\\|"); at != std::string::npos; at = line.find("\\|", at)) {
      line.replace(at, 2, "/");  // an escaped bar inside a cell
    }
    if (line.rfind("|", 0) != 0) {
      if (inside) break;
      if (line.rfind("#", 0) == 0) break;  // the next section: no table here
      continue;
    }
    inside = true;
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;  // the header and the rule
    auto& settings = rows[m[1]];
    const std::string cell = m[2];
    for (std::sregex_iterator it(cell.begin(), cell.end(), span), e; it != e; ++it) {
      settings.push_back((*it)[1]);
    }
  }
  return rows;
}

// Keys the prose or the block's comments name, not its YAML: each with a phrase of the document
// that must still be there (so that this list follows the text).
const std::vector<std::pair<std::string, std::string>> prose_keys = {
    {"time.periods", "or periods: N for a wave"},
    {"solvers.<solver>.levels.spacing", "or {spacing: h}"},
    {"solvers.<solver>.levels.dt", "optional dt, cfl per level"},
    {"solvers.<solver>.levels.cfl", "optional dt, cfl per level"},
    {"bodies.sphere", "'sphere' in 3D"},
    {"initial.taylor_green", "or {taylor_green: {...}}"},
    {"domain.back", "(+ back, front in 3D)"},
    {"domain.front", "(+ back, front in 3D)"},
    {"checks.solvers", "(`solver` or `solvers`)"},
    {"checks.above", "(`below`, `above`, both for a band)"},
    {"solvers.eulerian.refine_box", "option `refine_box`"},
    {"solvers.eulerian.growth", "`growth` (1.05)"},
    {"solvers.eulerian.max_spacing_ratio", "`max_spacing_ratio` (4)"},
    {"solvers.eulerian.cut_cells", "option `cut_cells: true`"},
    {"solvers.eulerian.pressure_solver", "`pressure_solver: auto`"},
    {"solvers.eulerian.cut_cell_merge", "`cut_cell_merge` (0.3)"},
};

struct DocumentedKeys {
  std::set<std::string> keys;
  std::vector<std::string> problems;  // what the extraction could not find
};

DocumentedKeys documented_keys() {
  DocumentedKeys d;
  const std::string doc = read_text(fs::path(PARALLAX_SOURCE_DIR) / "docs" / "scenes.md");
  if (doc.empty()) {
    d.problems.push_back("docs/scenes.md is missing or empty");
    return d;
  }
  const std::string block = yaml_block(doc);
  if (block.empty()) d.problems.push_back("no ```yaml block in docs/scenes.md");
  try {
    d.keys = key_paths(YAML::Load(block));
  } catch (const YAML::Exception& e) {
    d.problems.push_back(std::string("the ```yaml block is not YAML: ") + e.what());
  }
  const auto sides = table_after(doc, "## Boundary sides");
  const auto states = table_after(doc, "## Initial states");
  if (sides.size() < 5) d.problems.push_back(fmt::format("{} boundary kinds", sides.size()));
  if (states.size() < 6) d.problems.push_back(fmt::format("{} initial states", states.size()));
  for (const auto& [kind, settings] : sides) {
    d.keys.insert("domain.<side>." + kind);
    for (const auto& s : settings) d.keys.insert("domain.<side>." + kind + "." + s);
  }
  for (const auto& [state, settings] : states) {
    d.keys.insert("initial." + state);
    for (const auto& s : settings) d.keys.insert("initial." + state + "." + s);
  }
  for (const auto& [key, phrase] : prose_keys) {
    if (doc.find(phrase) == std::string::npos) {
      d.problems.push_back(fmt::format("'{}' no longer in the document (key {})", phrase, key));
    }
    d.keys.insert(key);
  }
  return d;
}

// ---- Runs ------------------------------------------------------------------------------------

using app_testing::Result;
using app_testing::shell;

fs::path scratch() {
  return fs::temp_directory_path() / "parallax_scene_keys";
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// One run of the table: a scene of validation/cases (or a scene's text), a solver and its level,
// the --set overrides, how it must end, and what to look at afterwards.
struct KeyRun {
  std::string name;
  std::string scene;  // a file name under validation/cases/ (no .yaml), or a scene's text
  std::string solver;
  std::vector<std::string> sets;
  int exit_code = 0;
  std::string status = "ok";  // of summary.json, when the run started
  std::string message;        // a part of the output or of summary.json's message
  std::function<void(const fs::path&)> check;
  std::string extra;   // further arguments of `parallax run`
  bool watch = false;  // watch checkpoint.h5 while it runs (checkpoints by wall time)
};

bool is_text(const std::string& scene) {
  return scene.find('\n') != std::string::npos;
}

fs::path scene_path(const KeyRun& r) {
  if (!is_text(r.scene)) {
    return fs::path(PARALLAX_SOURCE_DIR) / "validation" / "cases" / (r.scene + ".yaml");
  }
  const fs::path file = scratch() / (r.name + ".yaml");
  std::ofstream(file) << r.scene;
  return file;
}

// The keys a run sets: its scene's with the overrides applied, as the binary reads it.
std::set<std::string> run_keys(const KeyRun& r) {
  YAML::Node root = YAML::LoadFile(scene_path(r).string());
  YamlSource source{r.name, {}};
  for (const auto& s : r.sets) apply_override(root, s, source);
  return key_paths(root);
}

std::string command(const KeyRun& r, const fs::path& out) {
  std::string c = fmt::format("{} run {} --solver {} -q --out {}", PARALLAX_BINARY,
                              quoted(scene_path(r).string()), r.solver, quoted(out.string()));
  for (const auto& s : r.sets) c += " --set " + quoted(s);
  return c + (r.extra.empty() ? "" : " " + r.extra);
}

// Runs `command` while reading the step of `dir`/checkpoint.h5 every few milliseconds.
Result run_watching(const std::string& command, const fs::path& dir, std::set<long>& steps) {
  const fs::path log = dir.string() + ".log";
  const pid_t child = fork();
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", (command + " >" + quoted(log.string()) + " 2>&1").c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    try {
      if (fs::exists(dir / "checkpoint.h5")) {
        steps.insert(Checkpoint::open(dir / "checkpoint.h5").integer("run/step"));
      }
    } catch (const std::exception&) {
      // replaced while being opened: the next look sees the new one
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(log)};
}

// monitor.csv: the header's columns, and the distinct times of its rows.
struct Monitor {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::set<double> times;
  int column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  }
};

Monitor read_monitor(const fs::path& file) {
  Monitor m;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) m.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string c; std::getline(row, c, ',');) values.push_back(std::stod(c));
    if (!values.empty()) m.times.insert(values[0]);
    m.rows.push_back(values);
  }
  return m;
}

// The output times of fields.xdmf.
std::set<double> output_times(const fs::path& dir) {
  const std::string x = read_text(dir / "fields.xdmf");
  std::set<double> times;
  const std::regex time(R"(<Time Value="([^"]+)\")");
  for (std::sregex_iterator it(x.begin(), x.end(), time), e; it != e; ++it) {
    times.insert(std::stod((*it)[1]));
  }
  return times;
}

std::set<double> multiples(double interval, double end) {
  std::set<double> t;
  for (int i = 0; i * interval <= end * (1 + 1e-12); ++i) t.insert(i * interval);
  return t;
}

void expect_times(const std::set<double>& got, const std::set<double>& want) {
  ASSERT_EQ(got.size(), want.size())
      << fmt::format("{} against {}", fmt::join(got, ", "), fmt::join(want, ", "));
  auto g = got.begin();
  for (double w : want) EXPECT_NEAR(*g++, w, 1e-9 * std::max(1.0, w));
}

double metric(const Summary& s, const std::string& name) {
  const auto it = s.metrics.find(name);
  EXPECT_NE(it, s.metrics.end()) << "no metric " << name;
  return it == s.metrics.end() ? NAN : it->second;
}

// The largest advective Courant number max|u| dt / h over monitor.csv's rows after the first.
double courant_max(const fs::path& dir, double h) {
  const Monitor m = read_monitor(dir / "monitor.csv");
  const int dt = m.column("dt"), u = m.column("max_velocity");
  EXPECT_GE(dt, 0);
  EXPECT_GE(u, 0);
  double c = 0.0;
  for (std::size_t i = 1; i < m.rows.size() && dt >= 0 && u >= 0; ++i) {
    c = std::max(c, m.rows[i][dt] * m.rows[i][u] / h);
  }
  return c;
}

fs::path run_dir(const std::string& name) {
  return scratch() / name;
}

Summary summary_of(const std::string& name) {
  return read_summary(run_dir(name) / "summary.json");
}

// The largest of a monitor.csv column over the rows at t >= from.
double column_max(const Monitor& m, const std::string& name, double from) {
  const int c = m.column(name);
  EXPECT_GE(c, 0) << "no column " << name;
  double v = -INFINITY;
  for (const auto& row : m.rows) {
    if (c >= 0 && row[0] >= from) v = std::max(v, row[c]);
  }
  return v;
}

const std::string cavity16 = "solvers.eulerian.levels.0={cells: [16, 16]}";
const std::string cylinder_level = "solvers.eulerian.levels.0={spacing: 0.0125}";

// Taylor–Green in 3D: periodic in x and y, a wall at the back and a free-slip wall at the front.
const std::string taylor_green_3d = R"(name: taylor-green-3d-keys
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0, 0, 0], [1, 1, 1]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
  back: wall
  front: {wall: {slip: true}}
initial: {taylor_green: {velocity: 1.0}}
time: {end: 0.05}
solvers:
  eulerian: {levels: [{cells: [8, 8, 8]}]}
)";

std::vector<KeyRun> runs() {
  std::vector<KeyRun> r;
  // The schedules: fields every 0.1 s, checkpoints every 0.125 s, monitor rows every 0.05 s.
  r.push_back(
      {.name = "cavity_schedules",
       .scene = "cavity-re100",
       .solver = "eulerian",
       .sets = {cavity16, "time.end=0.5", "output.interval=0.1", "output.checkpoint_interval=0.125",
                "monitor.interval=0.05", "time.energy_growth_limit=1000", "initial=rest"},
       .check = [](const fs::path& dir) {
         expect_times(output_times(dir), multiples(0.1, 0.5));
         const Monitor m = read_monitor(dir / "monitor.csv");
         // A row at the first step at or past each multiple of the interval, and the end.
         const double dt = column_max(m, "dt", 0.0);
         const auto want = multiples(0.05, 0.5);
         ASSERT_EQ(m.times.size(), want.size()) << fmt::format("{}", fmt::join(m.times, ", "));
         auto t = m.times.begin();
         for (double w : want) {
           EXPECT_GE(*t, w - 1e-12);
           EXPECT_LT(*t++, w + dt);
         }
         EXPECT_GE(m.column("probe_centre_u"), 0) << "monitor.probes";
         const Checkpoint c = Checkpoint::open(dir / "checkpoint.h5");
         EXPECT_EQ(c.integer("run/checkpoint_taken"), 5) << "0, 0.125, ..., 0.5";
         const Summary s = read_summary(dir / "summary.json");
         EXPECT_EQ(s.scene, "cavity-re100");
         EXPECT_TRUE(s.metrics.count("ghia_max_deviation")) << "reference.ghia";
       }});
  // Checkpoints by wall time (every step here), watched while the run goes: one of a step between
  // the first and the last shows up (without the key only t = 0 and the end are written).
  r.push_back({.name = "cavity_wall_checkpoints",
               .scene = "cavity-re100",
               .solver = "eulerian",
               .sets = {cavity16, "time.end=1.5", "output.checkpoint_wall_seconds=1.0e-6",
                        "domain.left={wall: {slip: true}}"},
               .extra = "--no-fields",
               .watch = true});
  // A fixed step; a spectrum of the final state; a check written with 'solvers' and both bounds.
  r.push_back({.name = "taylor_green_dt",
               .scene = "taylor-green-2d",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [16, 16]}", "time.end=0.05",
                        "time.dt=0.005", "monitor.spectrum=16",
                        "checks.1={metric: divergence_max, solvers: [eulerian], kind: residual, "
                        "above: 0.0, below: 1.0e-10}"},
               .check = [](const fs::path& dir) {
                 EXPECT_EQ(read_summary(dir / "summary.json").steps, 10);
                 EXPECT_NE(read_text(dir / "spectrum.csv").find("Parseval checked"),
                           std::string::npos);
               }});
  r.push_back({.name = "taylor_green_level_dt",
               .scene = "taylor-green-2d",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [16, 16], dt: 0.0025}", "time.end=0.05"},
               .check = [](const fs::path& dir) {
                 EXPECT_EQ(read_summary(dir / "summary.json").steps, 20);
               }});
  // The Eulerian step is CFL / (|u|max sum_a 1/h_a): max |u| dt / h = CFL / 2 on a square grid.
  r.push_back(
      {.name = "taylor_green_cfl",
       .scene = "taylor-green-2d",
       .solver = "eulerian",
       .sets = {"solvers.eulerian.levels.0={cells: [16, 16]}", "time.end=0.05", "time.cfl=0.2"},
       .check = [](const fs::path& dir) {
         const double c = 2.0 * courant_max(dir, 1.0 / 16);
         EXPECT_GT(c, 0.9 * 0.2);
         EXPECT_LT(c, 1.001 * 0.2);
       }});
  r.push_back({.name = "taylor_green_level_cfl",
               .scene = "taylor-green-2d",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [16, 16], cfl: 0.2}", "time.end=0.05",
                        "time.cfl=0.5"},
               .check = [](const fs::path& dir) {
                 const double c = 2.0 * courant_max(dir, 1.0 / 16);
                 EXPECT_GT(c, 0.9 * 0.2);
                 EXPECT_LT(c, 1.001 * 0.2);
               }});
  // Two vortex wavelengths across the box: the energy decays at 4 nu k^2, k = 2 pi / 0.5.
  r.push_back({.name = "taylor_green_wavelength",
               .scene = "taylor-green-2d",
               .solver = "exact",
               .sets = {"initial.taylor_green.wavelength=0.5", "time.end=0.05"},
               .check = [](const fs::path& dir) {
                 const double k = 2.0 * M_PI / 0.5;
                 EXPECT_NEAR(
                     metric(read_summary(dir / "summary.json"), "kinetic_energy_decay_rate"),
                     4.0 * 0.01 * k * k, 1e-6 * k * k);
               }});
  // The label grid tangles at t = 0.36 s: the run stops unstable, as the scene's 'expect' says.
  r.push_back({.name = "taylor_green_labels_expect_unstable",
               .scene = "taylor-green-2d",
               .solver = "lagrangian",
               .exit_code = 2,
               .status = "unstable",
               .message = "the label grid is too distorted",
               .check =
                   [](const fs::path& dir) {
                     const Summary s = read_summary(dir / "summary.json");
                     EXPECT_GT(s.time, 0.3);
                     EXPECT_LT(s.time, 0.4);
                   },
               .extra = "--no-fields"});
  // A quarter of a period of a wave of half the box's length, with a gauge.
  r.push_back({.name = "gerstner_periods",
               .scene = "gerstner-deep",
               .solver = "exact",
               .sets = {"time.periods=0.25", "initial.gerstner.wavelength=0.5"},
               .check = [](const fs::path& dir) {
                 const Summary s = read_summary(dir / "summary.json");
                 const double period = 2.0 * M_PI / std::sqrt(9.81 * 2.0 * M_PI / 0.5);
                 EXPECT_NEAR(s.end_time, 0.25 * period, 1e-12);
                 EXPECT_NEAR(s.groups.at("kA"), 0.3, 1e-12);
                 EXPECT_GE(read_monitor(dir / "monitor.csv").column("gauge_middle"), 0);
               }});
  // Exact sides: the exact solution's velocity imposed at the top, an exact inflow at the bottom.
  r.push_back({.name = "gerstner_window_exact_sides",
               .scene = "gerstner-window",
               .solver = "eulerian",
               .sets = {"time.periods=0.05", "domain.bottom={inflow: {profile: exact}}"}});
  // Driven from rest by the body force: the flow starts.
  r.push_back({.name = "poiseuille_body_force",
               .scene = "poiseuille-2d",
               .solver = "eulerian",
               .sets = {"time.end=0.05"},
               .check = [](const fs::path& dir) {
                 EXPECT_GT(metric(read_summary(dir / "summary.json"), "max_velocity"), 0.0);
               }});
  r.push_back({.name = "hydrostatic_tank",
               .scene = "hydrostatic-tank",
               .solver = "sph",
               .sets = {"solvers.sph.levels.0={spacing: 0.1}", "time.end=0.1"}});
  // The sound speed sets SPH's acoustic step: half the default c0 = 20 sqrt(g H), half the steps.
  r.push_back({.name = "dam_break",
               .scene = "dam-break-2d",
               .solver = "sph",
               .sets = {"solvers.sph.levels.0={spacing: 0.1}", "time.end=0.1"},
               .check = [](const fs::path& dir) {
                 EXPECT_GT(metric(read_summary(dir / "summary.json"), "kinetic_energy"), 0.0);
               }});
  r.push_back(
      {.name = "dam_break_sound_speed",
       .scene = "dam-break-2d",
       .solver = "sph",
       .sets = {"solvers.sph.levels.0={spacing: 0.1}", "time.end=0.1", "fluid.sound_speed=44.3"},
       .check = [](const fs::path& dir) {
         const double ratio = static_cast<double>(summary_of("dam_break").steps) /
                              read_summary(dir / "summary.json").steps;
         EXPECT_GT(ratio, 1.8);
         EXPECT_LT(ratio, 2.2);
       }});
  // The random vortices hold about the energy asked for (the 32^2 grid resolves most of it).
  r.push_back({.name = "turbulence",
               .scene = "decaying-turbulence-2d",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [32, 32]}", "time.end=0.05",
                        "initial.turbulence.seed=3", "initial.turbulence.energy=0.25"},
               .check = [](const fs::path& dir) {
                 const Monitor m = read_monitor(dir / "monitor.csv");
                 const double e0 = m.rows.at(0).at(m.column("kinetic_energy"));
                 const double asked = 0.25 * 4.0 * M_PI * M_PI;  // rho E times the box's area
                 EXPECT_GT(e0, 0.85 * asked);
                 EXPECT_LT(e0, 1.02 * asked);
                 EXPECT_TRUE(fs::exists(dir / "spectrum.csv")) << "monitor.spectrum";
               }});
  // Brachet's vortex at half the speed and a wavelength of half the box: E = U^2 / 8 per unit
  // volume; the spectra at the scene's times, which the steps land on.
  r.push_back(
      {.name = "taylor_green_3d_brachet",
       .scene = "taylor-green-3d-re1600",
       .solver = "spectral",
       .sets = {"solvers.spectral.levels.0={cells: [16, 16, 16]}", "time.end=0.2",
                "initial.taylor_green_3d.velocity=0.5",
                "initial.taylor_green_3d.wavelength=3.141592653589793",
                "monitor.spectrum_times=[0.05, 0.1]"},
       .check = [](const fs::path& dir) {
         const Monitor m = read_monitor(dir / "monitor.csv");
         const double e0 = m.rows.at(0).at(m.column("kinetic_energy"));
         EXPECT_NEAR(e0 / std::pow(2.0 * M_PI, 3), 0.25 / 8.0, 1e-12);
         for (const auto& [file, time] :
              {std::pair{"spectrum_t0.05.csv", "0.05"}, std::pair{"spectrum_t0.1.csv", "0.1"}}) {
           const std::string text = read_text(dir / file);
           EXPECT_NE(text.find("Parseval checked"), std::string::npos) << file;
           EXPECT_NE(text.find(fmt::format("spectrum at t = {} s", time)), std::string::npos)
               << file;
         }
       }});
  // A standing wave under a lighter fluid (fluid.above), twice the amplitude and the level moved:
  // the surface's cos(kx) mode starts at a (the cells' exact shares of the liquid), the water's
  // volume stays that of the level's layer.
  r.push_back({.name = "standing_wave",
               .scene = "viscous-standing-wave",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [16, 32]}", "time.end=0.2",
                        "initial.standing_wave.amplitude=0.02", "initial.standing_wave.level=0.1",
                        "fluid.above.density=2.0", "fluid.above.viscosity=0.005"},
               .check = [](const fs::path& dir) {
                 const Monitor m = read_monitor(dir / "monitor.csv");
                 EXPECT_NEAR(m.rows.at(0).at(m.column("surface_amplitude")), 1.0, 1e-3);
                 const Summary s = read_summary(dir / "summary.json");
                 EXPECT_LT(s.metrics.at("liquid_volume_error"), 1e-12);
                 EXPECT_TRUE(s.metrics.count("amplitude_error_max"));
               }});
  // A smaller drop off the centre with twice the surface tension: Laplace's jump 2 sigma / R.
  r.push_back({.name = "static_drop",
               .scene = "static-drop",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [32, 32]}", "time.end=0.05",
                        "initial.drop.center=[0.45, 0.55]", "initial.drop.radius=0.15",
                        "fluid.surface_tension=2.0"},
               .check = [](const fs::path& dir) {
                 const Summary s = read_summary(dir / "summary.json");
                 EXPECT_LT(s.metrics.at("laplace_pressure_error"), 0.05);
                 EXPECT_LT(s.metrics.at("liquid_volume_error"), 1e-10);
               }});
  // The shear layer at twice the speed: |u| = U tanh(...) at the start, up to the small sine.
  r.push_back({.name = "shear_layer",
               .scene = "shear-layer-thin",
               .solver = "eulerian",
               .sets = {"solvers.eulerian.levels.0={cells: [16, 16]}", "time.end=0.02",
                        "initial.shear_layer.velocity=2.0", "initial.shear_layer.thickness=30",
                        "initial.shear_layer.perturbation=0.05"},
               .check = [](const fs::path& dir) {
                 const Monitor m = read_monitor(dir / "monitor.csv");
                 const double u0 = m.rows.at(0).at(m.column("max_velocity"));
                 EXPECT_GT(u0, 0.95 * 2.0);
                 EXPECT_LT(u0, 1.01 * 2.0);
               }});
  // The DFG channel at D/8: forces, reference values, cut cells (the scene's option).
  r.push_back({.name = "cylinder",
               .scene = "cylinder-dfg-2d1",
               .solver = "eulerian",
               .sets = {cylinder_level, "time.end=0.05"},
               .check = [](const fs::path& dir) {
                 const Summary s = read_summary(dir / "summary.json");
                 EXPECT_TRUE(s.errors.count("drag_coefficient")) << "reference.values";
                 EXPECT_GE(read_monitor(dir / "monitor.csv").column("drag_cylinder"), 0);
               }});
  // Twice the velocity and twice the length of the coefficients: the drag coefficient / 8.
  r.push_back(
      {.name = "cylinder_reference_scales",
       .scene = "cylinder-dfg-2d1",
       .solver = "eulerian",
       .sets = {cylinder_level, "time.end=0.05", "reference.velocity=0.4", "reference.length=0.2"},
       .check = [](const fs::path& dir) {
         const double base = metric(summary_of("cylinder"), "drag_coefficient");
         EXPECT_NEAR(metric(read_summary(dir / "summary.json"), "drag_coefficient"), base / 8.0,
                     1e-9 * std::abs(base));
       }});
  r.push_back({.name = "cylinder_cut_cell_merge",
               .scene = "cylinder-dfg-2d1",
               .solver = "eulerian",
               .sets = {cylinder_level, "time.end=0.05", "solvers.eulerian.cut_cell_merge=0.5"},
               .check = [](const fs::path& dir) {
                 EXPECT_NE(metric(read_summary(dir / "summary.json"), "drag_coefficient"),
                           metric(summary_of("cylinder"), "drag_coefficient"));
               }});
  // The stretched grid's own options, the staircase body and a uniform inflow.
  r.push_back({.name = "cylinder_grid_options",
               .scene = "cylinder-dfg-2d1",
               .solver = "eulerian",
               .sets = {cylinder_level, "time.end=0.05", "solvers.eulerian.cut_cells=false",
                        "solvers.eulerian.pressure_solver=multigrid", "solvers.eulerian.growth=1.2",
                        "solvers.eulerian.max_spacing_ratio=2",
                        "solvers.eulerian.refine_box=[0.0, 0.1, 0.6, 0.3]",
                        "domain.left={inflow: {profile: uniform, velocity: 0.3}}"},
               .check = [](const fs::path& dir) {
                 EXPECT_NE(read_summary(dir / "summary.json").resolution.cells,
                           summary_of("cylinder").resolution.cells);
               }});
  // The force statistics over t >= statistics_from only (the start-up's larger drag left out).
  r.push_back({.name = "cylinder_statistics_from",
               .scene = "cylinder-dfg-2d3",
               .solver = "eulerian",
               .sets = {cylinder_level, "time.end=0.05", "monitor.statistics_from=0.02"},
               .check = [](const fs::path& dir) {
                 const Monitor m = read_monitor(dir / "monitor.csv");
                 const double late = column_max(m, "drag_cylinder", 0.02);
                 EXPECT_NEAR(metric(read_summary(dir / "summary.json"), "drag_coefficient_max"),
                             late, 1e-12 * std::abs(late));
                 EXPECT_GT(column_max(m, "drag_cylinder", 0.0), late) << "nothing left out";
               }});
  r.push_back({.name = "taylor_green_3d", .scene = taylor_green_3d, .solver = "eulerian"});
  // A sphere is read, and refused: no solver builds bodies in 3D yet (docs/scenes.md, Bodies).
  r.push_back({.name = "sphere_3d",
               .scene = taylor_green_3d,
               .solver = "eulerian",
               .sets = {"bodies=[{name: ball, sphere: {center: [0.5, 0.5, 0.5], radius: 0.1}}]"},
               .exit_code = 1,
               .message = "immersed bodies are built in 2D only"});
  // The label solver builds neither bodies nor a body force: refused, not left out silently.
  r.push_back({.name = "labels_refuse_a_body",
               .scene = "taylor-green-2d",
               .solver = "lagrangian",
               .sets = {"bodies=[{name: c, circle: {center: [0.5, 0.5], radius: 0.1}}]"},
               .exit_code = 1,
               .message = "the label solver builds no immersed bodies"});
  r.push_back({.name = "labels_refuse_a_body_force",
               .scene = "taylor-green-2d",
               .solver = "lagrangian",
               .sets = {"body_force=[1.0, 0.0]"},
               .exit_code = 1,
               .message = "the label solver builds no body force term"});
  return r;
}

TEST(SceneKeys, TheDocumentListsItsKeys) {
  const DocumentedKeys d = documented_keys();
  EXPECT_TRUE(d.problems.empty()) << fmt::format("{}", fmt::join(d.problems, "; "));
  EXPECT_GE(d.keys.size(), 100u) << fmt::format("{}", fmt::join(d.keys, " "));
  RecordProperty("documented_keys", fmt::format("{}", fmt::join(d.keys, " ")));
  for (const char* key :
       {"output.checkpoint_interval", "monitor.spectrum", "domain.<side>.inflow.sine_half_period",
        "initial.turbulence.seed", "checks.against_level", "solvers.<solver>.expect"}) {
    EXPECT_TRUE(d.keys.count(key)) << key;
  }
}

TEST(SceneKeys, EveryDocumentedKeyIsSetByARunThatEndsAsTheKeyImplies) {
  const DocumentedKeys d = documented_keys();
  ASSERT_TRUE(d.problems.empty()) << fmt::format("{}", fmt::join(d.problems, "; "));
  fs::remove_all(scratch());
  fs::create_directories(scratch());
  std::set<std::string> covered;
  for (const KeyRun& r : runs()) {
    SCOPED_TRACE(r.name);
    const auto keys = run_keys(r);
    covered.insert(keys.begin(), keys.end());
    const fs::path out = run_dir(r.name);
    const std::string c = command(r, out);
    std::set<long> steps_seen;
    const Result result = r.watch ? run_watching(c, out, steps_seen) : shell(c);
    EXPECT_EQ(result.code, r.exit_code) << c << "\n" << result.output;
    if (r.watch && result.code == 0) {
      // A checkpoint of a step strictly between the first and the last was seen on disk.
      const long last = read_summary(out / "summary.json").steps;
      EXPECT_TRUE(std::any_of(steps_seen.begin(), steps_seen.end(), [&](long s) {
        return s > 0 && s < last;
      })) << fmt::format("checkpoint steps seen: {} of {}", fmt::join(steps_seen, ", "), last);
    }
    std::string message = result.output;
    if (fs::exists(out / "summary.json")) {
      const Summary s = read_summary(out / "summary.json");
      EXPECT_EQ(s.status, r.status) << c << "\n" << s.message;
      message += s.message;
    } else {
      EXPECT_NE(r.exit_code, 0) << c << ": no summary.json";
    }
    if (!r.message.empty()) EXPECT_NE(message.find(r.message), std::string::npos) << message;
    if (r.check && result.code == r.exit_code) r.check(out);
  }
  for (const auto& key : d.keys) {
    EXPECT_TRUE(covered.count(key))
        << "the documented key '" << key << "' is set by no run of this test";
  }
}

}  // namespace
}  // namespace parallax
