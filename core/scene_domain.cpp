// The scene's fluid, box, boundary sides and bodies.
#include <fmt/format.h>

#include <set>

#include "core/scene_parse.h"

namespace parallax::scene_parse {

Fluid fluid(const YamlNode& node) {
  node.only_keys({"density", "viscosity", "sound_speed", "above", "surface_tension"});
  Fluid f;
  f.density = node.require("density").positive();
  if (const auto nu = node.get("viscosity"); nu && !nu->is_null()) f.viscosity = nu->non_negative();
  if (const auto c = node.get("sound_speed"); c && !c->is_null()) f.sound_speed = c->positive();
  if (const auto above = node.get("above")) {
    above->only_keys({"density", "viscosity"});
    UpperFluid u;
    const YamlNode rho = above->require("density");
    u.density = rho.positive();
    if (u.density >= f.density) {
      rho.fail(fmt::format("the fluid above ({} kg/m^3) must be lighter than the liquid below ({})",
                           u.density, f.density));
    }
    if (const auto nu = above->get("viscosity"); nu && !nu->is_null()) {
      u.viscosity = nu->non_negative();
    }
    f.above = u;
  }
  if (const auto sigma = node.get("surface_tension"); sigma && !sigma->is_null()) {
    f.surface_tension = sigma->positive();
    if (!f.above) sigma->fail("surface tension acts between two phases: give 'fluid.above' too");
  }
  return f;
}

namespace {

const std::vector<std::string> kind_names = {"wall",     "inflow",       "outflow",
                                             "periodic", "free_surface", "exact"};

Boundary wall(const YamlNode& node, const Domain& d, Side side) {
  node.only_keys({"velocity", "slip"});
  Boundary b;
  b.kind = BoundaryKind::wall;
  b.slip = node.boolean_or("slip", false);
  if (const auto v = node.get("velocity")) {
    b.wall_velocity = v->vec(d.dim);
    if (b.wall_velocity[side_axis(side)] != 0.0) {
      v->fail(
          fmt::format("a wall moves along itself: the {}-component of the {} wall's velocity "
                      "must be 0",
                      "xyz"[side_axis(side)], side_name(side)));
    }
    if (b.slip && b.moving()) v->fail("a free-slip wall (slip: true) cannot also move");
  }
  return b;
}

Boundary inflow(const YamlNode& node) {
  node.only_keys({"profile", "velocity", "sine_half_period"});
  Boundary b;
  b.kind = BoundaryKind::inflow;
  if (node.has("sine_half_period"))
    b.sine_half_period = node.require("sine_half_period").positive();
  const std::string profile =
      node.get("profile") ? node.require("profile").choice({"uniform", "parabolic", "exact"})
                          : "uniform";
  b.profile = profile == "uniform"     ? InflowProfile::uniform
              : profile == "parabolic" ? InflowProfile::parabolic
                                       : InflowProfile::exact;
  if (b.profile == InflowProfile::exact) {
    if (node.has("velocity")) node.require("velocity").fail("an exact inflow takes no velocity");
  } else {
    b.inflow_velocity = node.require("velocity").positive();
  }
  return b;
}

Boundary plain(const std::string& kind) {
  Boundary b;
  b.kind = kind == "outflow"    ? BoundaryKind::outflow
           : kind == "periodic" ? BoundaryKind::periodic
           : kind == "exact"    ? BoundaryKind::exact
           : kind == "wall"     ? BoundaryKind::wall
                                : BoundaryKind::free_surface;
  return b;
}

Boundary boundary(const YamlNode& node, const Domain& d, Side side) {
  const std::string kind = node.single_key(kind_names, "boundary kind");
  if (node.is_scalar()) {
    if (kind == "inflow") node.fail("an inflow needs its settings: {inflow: {profile, velocity}}");
    return plain(kind);
  }
  const YamlNode body = node.require(kind);
  if (kind == "wall") return body.is_null() ? plain(kind) : wall(body, d, side);
  if (kind == "inflow") return inflow(body);
  body.only_keys(std::vector<std::string>{});
  return plain(kind);
}

}  // namespace

Domain domain(const YamlNode& node) {
  node.only_keys({"box", "left", "right", "bottom", "top", "back", "front"});
  Domain d;
  const YamlNode box = node.require("box");
  const auto corners = box.elements();
  if (corners.size() != 2) box.fail("'domain.box' is [[lower corner], [upper corner]]");
  const auto lo = corners[0].numbers(), hi = corners[1].numbers();
  if (lo.size() != hi.size() || lo.size() < 2 || lo.size() > 3) {
    box.fail("'domain.box' corners must both have 2 (2D) or 3 (3D) coordinates");
  }
  d.dim = static_cast<int>(lo.size());
  for (int a = 0; a < d.dim; ++a) {
    d.lo[a] = lo[a];
    d.hi[a] = hi[a];
    if (hi[a] <= lo[a]) {
      box.fail(fmt::format("'domain.box' is inverted along {}: upper {} is not above lower {}",
                           "xyz"[a], hi[a], lo[a]));
    }
  }
  if (d.dim == 2) d.lo[2] = 0.0, d.hi[2] = 1.0;
  for (Side side : all_sides) {
    const bool needed = side_axis(side) < d.dim;
    const auto entry = node.get(side_name(side));
    if (needed && (!entry || entry->is_null())) {
      node.fail(fmt::format(
          "missing boundary side '{}' in 'domain' (a {}D box needs {})", side_name(side), d.dim,
          d.dim == 2 ? "left, right, bottom, top" : "left, right, bottom, top, back, front"));
    }
    if (!needed && entry) entry->fail(fmt::format("a 2D domain has no '{}' side", side_name(side)));
    if (needed) d.sides[static_cast<int>(side)] = boundary(*entry, d, side);
  }
  return d;
}

std::vector<Body> bodies(const YamlNode& node, const Domain& d) {
  std::vector<Body> out;
  std::set<std::string> names;
  for (const auto& item : node.elements()) {
    item.only_keys({"name", "circle", "sphere"});
    Body b;
    b.name = item.require("name").text();
    if (!names.insert(b.name).second) item.fail(fmt::format("two bodies are named '{}'", b.name));
    const char* shape = d.dim == 2 ? "circle" : "sphere";
    const YamlNode geometry = item.require(shape);
    geometry.only_keys({"center", "radius"});
    b.center = geometry.require("center").vec(d.dim);
    b.radius = geometry.require("radius").positive();
    if (!d.contains(b.center, b.radius)) {
      geometry.fail(fmt::format("body '{}' (centre {}, radius {}) does not lie inside the domain",
                                b.name, fmt::join(b.center.data(), b.center.data() + d.dim, ", "),
                                b.radius));
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace parallax::scene_parse
