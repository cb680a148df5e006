// Rules that tie the keys of a scene together; each broken rule is one clear error.
#include <fmt/format.h>

#include "core/scene_parse.h"

namespace parallax::scene_parse {

namespace {

void periodic_pairs(const YamlNode& domain, const Domain& d) {
  for (int a = 0; a < d.dim; ++a) {
    const Side lower = static_cast<Side>(2 * a), upper = static_cast<Side>(2 * a + 1);
    const bool pl = d.side(lower).kind == BoundaryKind::periodic;
    const bool pu = d.side(upper).kind == BoundaryKind::periodic;
    if (pl != pu) {
      domain.require(side_name(pl ? upper : lower))
          .fail(fmt::format("'{}' is periodic, so '{}' must be periodic too",
                            side_name(pl ? lower : upper), side_name(pl ? upper : lower)));
    }
  }
}

void needs_periodic(const YamlNode& at, const Domain& d, int axes, const char* what) {
  for (int a = 0; a < axes; ++a) {
    if (!d.periodic(a)) {
      at.fail(fmt::format("{} needs a box periodic along {} (sides {} and {})", what, "xyz"[a],
                          side_name(static_cast<Side>(2 * a)),
                          side_name(static_cast<Side>(2 * a + 1))));
    }
  }
}

void needs_downward_gravity(const YamlNode& root, const Scene& s, const char* what) {
  if (!s.gravity) root.fail(fmt::format("{} needs gravity (a 'gravity' key)", what));
  const Vec& g = *s.gravity;
  if (g[1] >= 0.0 || g[0] != 0.0 || g[2] != 0.0) {
    root.require("gravity").fail(fmt::format("{} needs gravity along -y, [0, -g]", what));
  }
}

void initial_rules(const YamlNode& root, const Scene& s) {
  const auto init = root.get("initial");
  if (!init) return;
  const Domain& d = s.domain;
  if (s.initial_as<TaylorGreenState>()) needs_periodic(*init, d, 2, "a Taylor–Green vortex");
  if (s.initial_as<TaylorGreen3DState>()) {
    if (d.dim != 3) init->fail("Brachet's Taylor–Green vortex is posed in a 3D box");
    needs_periodic(*init, d, 3, "the 3D Taylor–Green vortex");
  }
  if (s.initial_as<GerstnerState>()) {
    needs_periodic(*init, d, 1, "a Gerstner wave");
    needs_downward_gravity(root, s, "a Gerstner wave");
  }
  if (s.initial_as<HydrostaticState>()) needs_downward_gravity(root, s, "a hydrostatic tank");
  if (s.initial_as<ShearLayerState>()) {
    needs_periodic(*init, d, d.dim, "the doubly periodic shear layer");
    if (d.dim != 2) init->fail("the doubly periodic shear layer is two-dimensional");
  }
  if (s.initial_as<TurbulenceState>()) {
    needs_periodic(*init, d, d.dim, "decaying turbulence");
    if (d.dim != 2) init->fail("the random-vortex field is built in 2D only");
  }
  if (s.initial_as<ColumnState>()) needs_downward_gravity(root, s, "a dam-break column");
  if (s.initial_as<StandingWaveState>()) {
    needs_periodic(*init, d, 1, "a standing wave");
    needs_downward_gravity(root, s, "a standing wave");
  }
  if (s.initial_as<PoiseuilleState>()) {
    needs_periodic(*init, d, 1, "Poiseuille flow");
    if (!s.body_force || (*s.body_force)[0] == 0.0 || (*s.body_force)[1] != 0.0) {
      init->fail("Poiseuille flow is driven by a 'body_force' along x, [a, 0]");
    }
    if (!s.fluid.viscous()) init->fail("Poiseuille flow needs a positive fluid.viscosity");
    for (Side side : {Side::bottom, Side::top}) {
      const Boundary& b = d.side(side);
      if (b.kind != BoundaryKind::wall || b.slip || b.moving()) {
        init->fail(
            fmt::format("Poiseuille flow needs a fixed no-slip wall at '{}'", side_name(side)));
      }
    }
  }
}

bool analytic(const Scene& s) {
  return s.initial_as<TaylorGreenState>() || s.initial_as<GerstnerState>() ||
         s.initial_as<PoiseuilleState>();
}

void boundary_rules(const YamlNode& root, const Scene& s) {
  const YamlNode domain = root.require("domain");
  periodic_pairs(domain, s.domain);
  for (int i = 0; i < 2 * s.domain.dim; ++i) {
    const Boundary& b = s.domain.sides[i];
    const bool exact = b.kind == BoundaryKind::exact ||
                       (b.kind == BoundaryKind::inflow && b.profile == InflowProfile::exact);
    if (exact && !analytic(s)) {
      domain.require(side_name(static_cast<Side>(i)))
          .fail(
              "an exact boundary needs an initial state with an exact solution "
              "(taylor_green, gerstner, poiseuille)");
    }
  }
}

void check_rules(const YamlNode& root, const Scene& s) {
  const auto node = root.get("checks");
  if (!node) return;
  const auto items = node->elements();
  for (std::size_t i = 0; i < s.checks.size(); ++i) {
    for (const auto& name : s.checks[i].solvers) {
      if (name == "exact") continue;
      const SolverBlock* block = s.solver(name);
      if (!block || block->levels.empty()) {
        items[i].fail(
            fmt::format("the check names solver '{}', which has no levels in this scene", name));
      }
      for (int level : s.checks[i].levels) {
        if (level < 0 || level >= static_cast<int>(block->levels.size())) {
          items[i].fail(fmt::format("the check names level {} of '{}', which has {} levels", level,
                                    name, block->levels.size()));
        }
      }
    }
    if (const std::string& b = s.checks[i].against; !b.empty()) {
      const SolverBlock* block = s.solver(b);
      if (!block || block->levels.empty()) {
        items[i].fail(fmt::format(
            "the check compares with solver '{}', which has no levels in this scene", b));
      }
      const auto level = s.checks[i].against_level;
      if (level && (*level < 0 || *level >= static_cast<int>(block->levels.size()))) {
        items[i].fail(fmt::format("'against_level' {} of '{}': it has {} levels", *level, b,
                                  block->levels.size()));
      }
    }
    if (s.checks[i].order && s.checks[i].levels.size() == 1) {
      items[i].fail("an order check needs at least two levels");
    }
  }
}

}  // namespace

void check_consistency(const YamlNode& root, const Scene& s) {
  for (const char* key : {"gravity", "body_force"}) {
    const auto& v = std::string(key) == "gravity" ? s.gravity : s.body_force;
    if (v && v->norm() == 0.0) {
      root.require(key).fail(fmt::format("'{}' is zero; leave the key out instead", key));
    }
  }
  boundary_rules(root, s);
  initial_rules(root, s);
  check_rules(root, s);
}

}  // namespace parallax::scene_parse
