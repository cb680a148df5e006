#include "core/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/errors.h"
#include "core/scene_parse.h"

namespace parallax {

double Boundary::inflow_factor(double t) const {
  return sine_half_period > 0.0 ? std::sin(std::numbers::pi * t / sine_half_period) : 1.0;
}

const char* side_name(Side s) {
  static const char* names[] = {"left", "right", "bottom", "top", "back", "front"};
  return names[static_cast<int>(s)];
}

const char* boundary_kind_name(BoundaryKind k) {
  static const char* names[] = {"wall", "inflow", "outflow", "periodic", "free_surface", "exact"};
  return names[static_cast<int>(k)];
}

const char* check_kind_name(CheckKind kind) {
  static const char* names[] = {"reference", "cross", "residual", "health", "benchmark"};
  return names[static_cast<int>(kind)];
}

const char* initial_name(const InitialState& s) {
  static const char* names[] = {
      "rest",       "taylor_green", "gerstner",        "poiseuille",    "hydrostatic", "column",
      "turbulence", "shear_layer",  "taylor_green_3d", "standing_wave", "drop"};
  return names[s.index()];
}

UpperFluid Fluid::upper() const {
  if (above) return *above;
  UpperFluid air;
  if (viscous()) air.viscosity = 1.8e-5 / air.density;
  return air;
}

bool Domain::has(BoundaryKind k) const {
  for (int s = 0; s < 2 * dim; ++s) {
    if (sides[s].kind == k) return true;
  }
  return false;
}

bool Domain::contains(const Vec& p, double margin) const {
  for (int a = 0; a < dim; ++a) {
    if (p[a] < lo[a] + margin || p[a] > hi[a] - margin) return false;
  }
  return true;
}

const SolverBlock* Scene::solver(const std::string& name) const {
  const auto it = solvers.find(name);
  return it == solvers.end() ? nullptr : &it->second;
}

const Resolution& Scene::level(const std::string& solver_name, int level) const {
  const SolverBlock* block = solver(solver_name);
  if (!block || block->levels.empty()) {
    throw InputError(fmt::format("{}: scene '{}' has no levels for solver '{}' (solvers.{}.levels)",
                                 file, name, solver_name, solver_name));
  }
  if (level < 0 || level >= static_cast<int>(block->levels.size())) {
    throw InputError(fmt::format("{}: level {} does not exist for solver '{}' (levels 0 to {})",
                                 file, level, solver_name, block->levels.size() - 1));
  }
  return block->levels[level];
}

std::optional<double> Scene::wave_period() const {
  const auto* wave = initial_as<GerstnerState>();
  if (!wave || !gravity) return std::nullopt;
  const double k = 2.0 * std::numbers::pi / wave->wavelength;
  return 2.0 * std::numbers::pi / std::sqrt(gravity->norm() * k);
}

std::array<int, 3> Scene::cells(const Resolution& level, int at_least) const {
  std::array<int, 3> n{1, 1, 1};
  for (int a = 0; a < domain.dim; ++a) {
    n[a] =
        level.cells.empty()
            ? std::max(at_least, static_cast<int>(std::lround(domain.length(a) / *level.spacing)))
            : level.cells[a];
  }
  return n;
}

namespace {

std::string file_label(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::optional<Vec> acceleration(const YamlNode& root, const char* key, int dim) {
  const auto node = root.get(key);
  if (!node || node->is_null()) return std::nullopt;
  return node->vec(dim);
}

Scene read_scene(const YamlNode& root, const SolverSchemas& schemas) {
  root.only_keys({"name", "about", "fluid", "gravity", "body_force", "domain", "bodies", "initial",
                  "time", "output", "monitor", "reference", "checks", "sweeps", "solvers"});
  Scene scene;
  scene.name = root.require("name").text();
  scene.about = root.text_or("about", "");
  scene.fluid = scene_parse::fluid(root.require("fluid"));
  scene.domain = scene_parse::domain(root.require("domain"));
  const int dim = scene.domain.dim;
  scene.gravity = acceleration(root, "gravity", dim);
  scene.body_force = acceleration(root, "body_force", dim);
  if (const auto b = root.get("bodies")) scene.bodies = scene_parse::bodies(*b, scene.domain);
  if (const auto init = root.get("initial")) {
    scene.initial = scene_parse::initial(*init, scene.domain);
  }
  scene.time = scene_parse::time(root.require("time"), scene);
  if (const auto o = root.get("output")) scene.output = scene_parse::output(*o);
  if (const auto m = root.get("monitor")) scene.monitor = scene_parse::monitor(*m, scene);
  if (const auto r = root.get("reference")) scene.reference = scene_parse::reference(*r);
  if (const auto c = root.get("checks")) scene.checks = scene_parse::checks(*c, schemas);
  if (const auto w = root.get("sweeps")) scene.sweeps = scene_parse::sweeps(*w, schemas);
  if (const auto s = root.get("solvers")) {
    scene.solvers = scene_parse::solvers(*s, scene.domain, schemas);
  }
  scene_parse::check_consistency(root, scene);
  return scene;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file_label_text,
                  const std::vector<std::string>& overrides, const SolverSchemas& schemas) {
  YamlSource source{file_label_text, {}};
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // YAML indents with spaces only; a tab gives yaml-cpp's "illegal map value" or the like far
    // from the point. Name the first tab when there is one, at or before the error's line.
    std::string hint;
    int line = 1, column = 1;
    for (const char c : text) {
      if (c == '\t') {
        if (e.mark.line < 0 || line <= e.mark.line + 1)
          hint = fmt::format(" (line {} column {} holds a tab: YAML indents with spaces)", line,
                             column);
        break;
      }
      if (c == '\n')
        ++line, column = 1;
      else
        ++column;
    }
    throw InputError(fmt::format("{}:{}:{}: not valid YAML: {}{}", file_label_text, e.mark.line + 1,
                                 e.mark.column + 1, e.msg, hint));
  }
  if (!document.IsMap()) {
    throw InputError(
        fmt::format("{}: a scene is a YAML map (name, fluid, domain, time, ...)", file_label_text));
  }
  require_unique_keys(document, file_label_text);
  for (const auto& o : overrides) apply_override(document, o, source);
  Scene scene = read_scene(YamlNode(document, "", &source), schemas);
  YAML::Emitter resolved;
  resolved << document;
  scene.text = resolved.c_str();
  scene.file = file_label_text;
  return scene;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides,
                 const SolverSchemas& schemas) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: is a directory, not a scene file (give a .yaml file)", path));
  if (!std::filesystem::exists(path, ec))
    throw InputError(fmt::format("{}: no such scene file", path));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot read the scene file", path));
  std::stringstream buffer;
  buffer << in.rdbuf();
  Scene scene = parse_scene(buffer.str(), file_label(path), overrides, schemas);
  scene.file = path;
  return scene;
}

}  // namespace parallax
