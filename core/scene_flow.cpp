// The scene's initial state, time control, output schedule and monitors.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "core/scene_parse.h"

namespace parallax::scene_parse {

namespace {

// A wavelength that tiles the box along x (Taylor–Green also along y).
double tiling_wavelength(const YamlNode& node, const Domain& d, int axes) {
  const double box = d.length(0);
  if (!node.has("wavelength")) return box;
  const double w = node.require("wavelength").positive();
  for (int a = 0; a < axes; ++a) {
    const double periods = d.length(a) / w;
    if (std::abs(periods - std::round(periods)) > 1e-9 * periods || std::round(periods) < 1) {
      node.require("wavelength")
          .fail(fmt::format("wavelength {} does not tile the box ({} along {})", w, d.length(a),
                            "xyz"[a]));
    }
  }
  return w;
}

}  // namespace

InitialState initial(const YamlNode& node, const Domain& d) {
  const std::vector<std::string> kinds = {
      "rest",       "taylor_green", "gerstner",        "poiseuille",    "hydrostatic", "column",
      "turbulence", "shear_layer",  "taylor_green_3d", "standing_wave", "drop"};
  const std::string kind = node.single_key(kinds, "initial state");
  if (node.is_scalar()) {
    if (kind == "rest") return RestState{};
    if (kind == "poiseuille") return PoiseuilleState{};
    node.fail(
        fmt::format("the initial state '{}' needs its settings: {{{}: {{...}}}}", kind, kind));
  }
  const YamlNode p = node.require(kind);
  if (kind == "rest" || kind == "poiseuille") {
    p.only_keys(std::vector<std::string>{});
    return kind == "rest" ? InitialState{RestState{}} : InitialState{PoiseuilleState{}};
  }
  if (kind == "taylor_green") {
    p.only_keys({"velocity", "wavelength"});
    return TaylorGreenState{p.require("velocity").positive(), tiling_wavelength(p, d, 2)};
  }
  if (kind == "taylor_green_3d") {
    p.only_keys({"velocity", "wavelength"});
    return TaylorGreen3DState{p.require("velocity").positive(), tiling_wavelength(p, d, d.dim)};
  }
  if (kind == "gerstner") {
    p.only_keys({"steepness", "wavelength"});
    const YamlNode ka = p.require("steepness");
    const double steepness = ka.positive();
    if (steepness >= 1.0) {
      ka.fail(
          fmt::format("steepness kA = {} is at or past the cusp: Gerstner's wave exists only for "
                      "kA < 1 (the crest becomes a cusp at kA = 1)",
                      steepness));
    }
    return GerstnerState{tiling_wavelength(p, d, 1), steepness};
  }
  if (kind == "turbulence") {
    p.only_keys({"energy", "peak_wavenumber", "seed"});
    TurbulenceState t;
    t.energy = p.require("energy").positive();
    const YamlNode k0 = p.require("peak_wavenumber");
    t.peak_wavenumber = k0.positive();
    for (int a = 0; a < d.dim; ++a) {
      // Four fundamentals at least below k0, so that the spectrum's peak is a peak.
      if (t.peak_wavenumber * d.length(a) < 4.0 * 2.0 * std::numbers::pi) {
        k0.fail(
            fmt::format("peak_wavenumber {} is below 4 fundamentals of the box along {} "
                        "(2 pi / {} each): the spectrum would have no peak",
                        t.peak_wavenumber, "xyz"[a], d.length(a)));
      }
    }
    if (p.has("seed")) {
      const YamlNode seed = p.require("seed");
      const long v = seed.integer();
      if (v < 0) seed.fail("seed is a whole number >= 0");
      t.seed = static_cast<unsigned long>(v);
    }
    return t;
  }
  if (kind == "shear_layer") {
    p.only_keys({"thickness", "perturbation", "velocity"});
    ShearLayerState l;
    l.thickness = p.require("thickness").positive();
    l.perturbation = p.require("perturbation").positive();
    if (p.has("velocity")) l.velocity = p.require("velocity").positive();
    if (std::abs(d.length(0) - d.length(1)) > 1e-12 * d.length(0)) {
      p.fail("the doubly periodic shear layer is posed on a square box");
    }
    return l;
  }
  if (kind == "drop") {
    p.only_keys({"center", "radius"});
    DropState drop;
    drop.center = p.require("center").vec(d.dim);
    const YamlNode r = p.require("radius");
    drop.radius = r.positive();
    for (int a = 0; a < d.dim; ++a) {
      if (drop.center[a] - drop.radius <= d.lo[a] || drop.center[a] + drop.radius >= d.hi[a]) {
        r.fail(fmt::format("the drop (radius {}) does not lie inside the box along {}", drop.radius,
                           "xyz"[a]));
      }
    }
    return drop;
  }
  if (kind == "standing_wave") {
    p.only_keys({"level", "amplitude", "wavelength"});
    StandingWaveState w;
    const YamlNode level = p.require("level"), amplitude = p.require("amplitude");
    w.level = level.number();
    w.amplitude = amplitude.positive();
    w.wavelength = tiling_wavelength(p, d, 1);
    if (w.level - w.amplitude <= d.lo[1] || w.level + w.amplitude >= d.hi[1]) {
      level.fail(fmt::format("the surface {} +- {} must lie inside the box's height [{}, {}]",
                             w.level, w.amplitude, d.lo[1], d.hi[1]));
    }
    if (w.amplitude * 2.0 * std::numbers::pi / w.wavelength > 0.3) {
      amplitude.fail(
          fmt::format("ka = {:.3g}: the standing wave is a small-amplitude solution "
                      "(ka <= 0.3)",
                      w.amplitude * 2.0 * std::numbers::pi / w.wavelength));
    }
    return w;
  }
  if (kind == "hydrostatic") {
    p.only_keys({"depth"});
    const YamlNode depth = p.require("depth");
    const double h = depth.positive();
    if (h > d.length(1) * (1 + 1e-12)) {
      depth.fail(fmt::format("depth {} exceeds the box height {}", h, d.length(1)));
    }
    return HydrostaticState{h};
  }
  p.only_keys({"box"});
  const YamlNode box = p.require("box");
  const auto corners = box.elements();
  if (corners.size() != 2) box.fail("'initial.column.box' is [[lower corner], [upper corner]]");
  ColumnState c{corners[0].vec(d.dim), corners[1].vec(d.dim)};
  for (int a = 0; a < d.dim; ++a) {
    if (c.hi[a] <= c.lo[a]) box.fail(fmt::format("the column box is inverted along {}", "xyz"[a]));
    if (c.lo[a] < d.lo[a] - 1e-12 || c.hi[a] > d.hi[a] + 1e-12) {
      box.fail("the column does not lie inside the domain box");
    }
  }
  return c;
}

TimeControl time(const YamlNode& node, const Scene& scene) {
  node.only_keys({"end", "periods", "cfl", "dt", "energy_growth_limit"});
  TimeControl t;
  const bool has_end = node.has("end"), has_periods = node.has("periods");
  if (has_end == has_periods) {
    node.fail(has_end ? "give 'time.end' or 'time.periods', not both"
                      : "missing key 'end' in 'time' (or 'periods' for a wave)");
  }
  if (has_end) {
    t.end = node.require("end").positive();
  } else {
    const auto period = scene.wave_period();
    if (!period) {
      node.require("periods").fail(
          "'time.periods' needs a wave: a gerstner initial state and gravity");
    }
    t.end = node.require("periods").positive() * *period;
  }
  t.cfl = node.number_or("cfl", t.cfl);
  if (t.cfl <= 0.0 || t.cfl > 10.0) node.require("cfl").fail("'time.cfl' must be in (0, 10]");
  if (node.has("dt")) t.dt = node.require("dt").positive();
  t.energy_growth_limit = node.number_or("energy_growth_limit", t.energy_growth_limit);
  if (t.energy_growth_limit <= 1.0) {
    node.require("energy_growth_limit").fail("'time.energy_growth_limit' must be above 1");
  }
  return t;
}

OutputControl output(const YamlNode& node) {
  node.only_keys({"interval", "checkpoint_interval", "checkpoint_wall_seconds"});
  OutputControl o;
  if (node.has("interval")) o.interval = node.require("interval").positive();
  if (node.has("checkpoint_interval")) {
    o.checkpoint_interval = node.require("checkpoint_interval").positive();
  }
  o.checkpoint_wall_seconds = node.number_or("checkpoint_wall_seconds", o.checkpoint_wall_seconds);
  if (o.checkpoint_wall_seconds <= 0.0) {
    node.require("checkpoint_wall_seconds").fail("must be positive");
  }
  return o;
}

MonitorControl monitor(const YamlNode& node, const Scene& scene) {
  node.only_keys(
      {"interval", "probes", "gauges", "forces", "statistics_from", "spectrum", "spectrum_times"});
  MonitorControl m;
  const Domain& d = scene.domain;
  if (node.has("interval")) m.interval = node.require("interval").positive();
  if (node.has("statistics_from")) {
    m.statistics_from = node.require("statistics_from").non_negative();
    if (m.statistics_from >= scene.time.end) {
      node.require("statistics_from")
          .fail(
              fmt::format("'monitor.statistics_from' ({:g} s) must come before the end of the run "
                          "({:g} s)",
                          m.statistics_from, scene.time.end));
    }
  }
  if (node.has("spectrum")) {
    const YamlNode n = node.require("spectrum");
    const long v = n.integer();
    if (v < 8 || v > 4096) n.fail("'monitor.spectrum' is a sample grid of 8 to 4096 points a side");
    m.spectrum = static_cast<int>(v);
  }
  if (const auto times = node.get("spectrum_times")) {
    if (m.spectrum <= 0) {
      times->fail("'monitor.spectrum_times' needs 'monitor.spectrum', the sample grid");
    }
    for (const auto& item : times->elements()) {
      const double t = item.positive();
      if (t >= scene.time.end) {
        item.fail(
            fmt::format("spectrum time {:g} s is not before the end of the run ({:g} s; the "
                        "final state's spectrum is taken anyway)",
                        t, scene.time.end));
      }
      if (!m.spectrum_times.empty() && t <= m.spectrum_times.back()) {
        item.fail("'monitor.spectrum_times' are increasing");
      }
      m.spectrum_times.push_back(t);
    }
  }
  if (const auto probes = node.get("probes")) {
    for (const auto& [name, value] : probes->entries()) {
      Probe p{name, value.vec(d.dim)};
      if (!d.contains(p.point)) value.fail(fmt::format("probe '{}' lies outside the domain", name));
      m.probes.push_back(p);
    }
  }
  if (const auto gauges = node.get("gauges")) {
    for (const auto& [name, value] : gauges->entries()) {
      const double x = value.number();
      if (x < d.lo[0] || x > d.hi[0])
        value.fail(fmt::format("gauge '{}' lies outside the domain", name));
      m.gauges.push_back({name, x});
    }
  }
  if (const auto forces = node.get("forces")) {
    std::vector<std::string> names;
    for (const auto& b : scene.bodies) names.push_back(b.name);
    for (const auto& item : forces->elements()) {
      const std::string body = item.text();
      if (std::find(names.begin(), names.end(), body) == names.end()) {
        const std::string near = closest_match(body, names);
        item.fail(fmt::format("forces on '{}': there is no body of that name{}", body,
                              near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      m.forces.push_back(body);
    }
  }
  return m;
}

}  // namespace parallax::scene_parse
