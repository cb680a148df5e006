#include "lagrangian/label_flow.h"

#include <fmt/format.h>

#include <cmath>

namespace parallax::lagrangian {

namespace {

// Element edges from b_lo to b_hi whose heights grow geometrically downwards, the bottom one
// `grading` times the top one (uniform for grading 1).
std::vector<double> graded_edges(double b_lo, double b_hi, int n, double grading) {
  std::vector<double> heights(n);
  const double r = n > 1 ? std::pow(grading, 1.0 / (n - 1)) : 1.0;
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += (heights[k] = std::pow(r, k));  // k = 0 at the top
  std::vector<double> edges(n + 1);
  edges[n] = b_hi;
  for (int k = 0; k < n; ++k) edges[n - 1 - k] = edges[n - k] - (b_hi - b_lo) * heights[k] / total;
  edges[0] = b_lo;
  return edges;
}

std::vector<double> uniform_edges(double lo, double hi, int n) {
  std::vector<double> edges(n + 1);
  for (int k = 0; k <= n; ++k) edges[k] = lo + (hi - lo) * k / n;
  return edges;
}

// Labels = initial positions on a box periodic in both directions, uniform elements.
LabelGridSpec periodic_grid(const Domain& d, int na, int nb) {
  LabelGridSpec s;
  s.elements_a = na;
  s.elements_b = nb;
  s.a0 = d.lo[0];
  s.length_a = d.length(0);
  s.b_edges = uniform_edges(d.lo[1], d.hi[1], nb);
  s.periodic_b = true;
  return s;
}

bool sides_are(const Domain& d, BoundaryKind left_right, BoundaryKind bottom, BoundaryKind top) {
  return d.side(Side::left).kind == left_right && d.side(Side::right).kind == left_right &&
         d.side(Side::bottom).kind == bottom && d.side(Side::top).kind == top;
}

}  // namespace

GerstnerLabels::GerstnerLabels(const Scene& scene)
    : wave_(Gerstner::from_scene(scene)), domain_(scene.domain) {}

LabelGridSpec GerstnerLabels::grid(int na, int nb, double grading) const {
  LabelGridSpec s;
  s.elements_a = na;
  s.elements_b = nb;
  s.a0 = domain_.lo[0];
  s.length_a = domain_.length(0);
  s.b_edges = graded_edges(domain_.lo[1], 0.0, nb, grading);
  return s;
}

Vec GerstnerLabels::velocity(const Vec& x, double t) const {
  return wave_.in_fluid(x, t) ? wave_.velocity(x, t) : Vec::Constant(NAN);
}

double GerstnerLabels::pressure(const Vec& x, double t) const {
  return wave_.in_fluid(x, t) ? wave_.pressure(x, t) : NAN;
}

TaylorGreenLabels::TaylorGreenLabels(const Scene& scene)
    : tg_(TaylorGreen::from_scene(scene)),
      domain_(scene.domain),
      u0_(std::get<TaylorGreenState>(scene.initial).velocity) {}

double TaylorGreenLabels::cauchy_reference(double, double, const Vec& x, double jac,
                                           double t) const {
  // w = v_x - u_y = 2 U k cos(kx) cos(ky) F(t) for u = -U cos kx sin ky F, v = U sin kx cos ky F.
  const double k = tg_.wavenumber();
  const Vec r = x - domain_.lo;
  return jac * 2.0 * u0_ * k * std::cos(k * r[0]) * std::cos(k * r[1]) * tg_.decay(t);
}

LabelGridSpec TaylorGreenLabels::grid(int na, int nb, double) const {
  return periodic_grid(domain_, na, nb);
}

TurbulenceLabels::TurbulenceLabels(const Scene& scene)
    : field_(RandomVortices::from_scene(scene)), domain_(scene.domain) {}

LabelGridSpec TurbulenceLabels::grid(int na, int nb, double) const {
  return periodic_grid(domain_, na, nb);
}

std::unique_ptr<LabelFlow> make_label_flow(const Scene& scene, std::string* why) {
  const Domain& d = scene.domain;
  if (d.dim != 2) {
    *why = "the label solver is two-dimensional";
    return nullptr;
  }
  // Terms the label dynamics do not build: refused, never silently left out.
  if (!scene.bodies.empty()) {
    *why = "the label solver builds no immersed bodies";
    return nullptr;
  }
  if (scene.body_force) {
    *why = "the label solver builds no body force term";
    return nullptr;
  }
  if (scene.initial_as<GerstnerState>()) {
    if (!sides_are(d, BoundaryKind::periodic, BoundaryKind::exact, BoundaryKind::free_surface)) {
      *why =
          "a Gerstner wave in labels needs periodic sides, an exact bottom label line and a free "
          "surface on top (the label lines of a window with fixed boundaries leave it)";
      return nullptr;
    }
    if (scene.fluid.viscous()) {
      *why = "Gerstner's wave is an inviscid solution; remove the viscosity";
      return nullptr;
    }
    if (d.hi[1] != 0.0 || d.lo[1] >= 0.0) {
      *why =
          "the labels of a Gerstner wave run from the bottom line b = lo_y < 0 to the surface b = "
          "0: "
          "the box must end at y = 0";
      return nullptr;
    }
    return std::make_unique<GerstnerLabels>(scene);
  }
  const bool taylor_green = scene.initial_as<TaylorGreenState>() != nullptr;
  if (taylor_green || scene.initial_as<TurbulenceState>()) {
    if (!sides_are(d, BoundaryKind::periodic, BoundaryKind::periodic, BoundaryKind::periodic)) {
      *why = fmt::format("{} in labels needs a box periodic in both directions",
                         taylor_green ? "the Taylor–Green vortex" : "turbulence");
      return nullptr;
    }
    if (scene.gravity) {
      *why = "gravity in a fully periodic label box has no hydrostatic balance to act against";
      return nullptr;
    }
    if (taylor_green) return std::make_unique<TaylorGreenLabels>(scene);
    return std::make_unique<TurbulenceLabels>(scene);
  }
  *why =
      "the label solver runs Gerstner waves (free surface, exact bottom line), the periodic "
      "Taylor–Green vortex and periodic turbulence; walls would need sliding label constraints, "
      "which it does not have";
  return nullptr;
}

}  // namespace parallax::lagrangian
