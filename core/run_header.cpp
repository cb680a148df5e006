#include "core/run_header.h"

#include <fmt/format.h>

#include "core/units.h"

namespace parallax {

std::map<std::string, double> run_groups(const Scene& scene) {
  std::map<std::string, double> out;
  for (const auto& g : buckingham(scene_quantities(scene)).groups) out[g.name] = g.value;
  return out;
}

std::string describe_groups(const Scene& scene) {
  const PiAnalysis pi = buckingham(scene_quantities(scene));
  std::string out;
  for (const auto& q : pi.quantities) {
    out +=
        fmt::format("    {:<6} = {:<12.6g} {:<16} {}\n", q.symbol, q.value, q.dim.str(), q.meaning);
  }
  out += fmt::format("  {} quantities, dimension matrix rank {}: {} independent groups\n",
                     pi.quantities.size(), pi.rank, pi.groups.size());
  for (const auto& g : pi.groups) {
    out += fmt::format("    {:<10} = {:<12.6g} {:<18} {}\n", g.name, g.value, g.formula, g.meaning);
  }
  return out;
}

std::string describe_terms(const Scene& scene, const Solver& solver) {
  std::string out;
  for (const auto& t : solver.terms(scene)) {
    out += fmt::format("    {:<28} {}\n", t.name, t.detail);
  }
  return out;
}

std::string describe_bounds(const Scene& scene, const Solver& solver, const Resolution& level) {
  std::string out;
  for (const auto& b : solver.bounds(scene, level)) {
    out += fmt::format("    {:<22} dt <= {:<12.4g} {}\n", b.name, b.dt, b.formula);
  }
  return out;
}

std::string describe_resolution(const Resolution& level) {
  std::string out = level.cells.empty() ? fmt::format("spacing {:g} m", *level.spacing)
                                        : fmt::format("cells {}", fmt::join(level.cells, " x "));
  if (level.dt) out += fmt::format(", dt {:g} s", *level.dt);
  if (level.cfl) out += fmt::format(", CFL {:g}", *level.cfl);
  return out;
}

void print_run_header(const Scene& scene, const Solver& solver, const Resolution& level,
                      int level_index, const std::filesystem::path& dir) {
  fmt::print("parallax {}: scene '{}' ({}), solver {}, level {} ({})\n", PARALLAX_VERSION,
             scene.name, scene.file, solver.name(), level_index, describe_resolution(level));
  if (!scene.about.empty()) fmt::print("  {}\n", scene.about);
  fmt::print("  dimensionless groups:\n{}", describe_groups(scene));
  fmt::print("  terms built:\n{}", describe_terms(scene, solver));
  fmt::print("  stability bounds:\n{}", describe_bounds(scene, solver, level));
  if (scene.beyond_bounds) {
    fmt::print(
        "  beyond bounds: steps above these bounds are taken, not refused (--beyond-bounds)\n");
  }
  fmt::print("  end time {:g} s; output to {}\n", scene.time.end, dir.string());
  std::fflush(stdout);
}

}  // namespace parallax
