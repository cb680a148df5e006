#include "sph/terms.h"

#include <fmt/format.h>

#include "sph/walls.h"

namespace parallax::sph {

Resolution representative_level(const Scene& scene) {
  if (const SolverBlock* b = scene.solver("sph"); b && !b->levels.empty()) return b->levels[0];
  Resolution r;
  r.spacing = scene.domain.length(0) / 50.0;
  return r;
}

namespace {

std::string wall_detail(const Scene& scene, const Settings& s) {
  std::string sides;
  for (int i = 0; i < 2 * scene.domain.dim; ++i) {
    const Boundary& b = scene.domain.sides[i];
    if (b.kind != BoundaryKind::wall) continue;
    sides += fmt::format("{}{} {}", sides.empty() ? "" : ", ", side_name(static_cast<Side>(i)),
                         b.slip       ? "free-slip"
                         : b.moving() ? "moving"
                                      : "no-slip");
  }
  return fmt::format("Adami et al. 2012 dummies, {} layers ({})", wall_layers(s), sides);
}

}  // namespace

std::vector<Term> describe_terms(const Scene& scene, const Settings& s) {
  std::vector<Term> t = {
      {"smoothing kernel",
       fmt::format("{}, h = {:g} dx = {:.4g} m", kernel_label(s.kernel), s.h_over_dx, s.h)},
      {"equation of state", fmt::format("Tait, gamma = 7, c0 = {:.4g} m/s", s.c0)},
      {"continuity", "sum_b m_b u_ab . grad W_ab (seed §11.3.1.1)"},
      {"pressure gradient", s.tensile_control
                                ? "-sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad W_ab; where p_a < 0 "
                                  "-sum_b m_b (p_b - p_a)/(rho_a rho_b) grad W_ab (Sun et al. 2018 "
                                  "tensile instability control)"
                                : "-sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad W_ab"}};
  if (s.delta > 0.0) {
    t.push_back({"density diffusion",
                 fmt::format("delta-SPH (Molteni & Colagrossi 2009), delta = {:g}{}", s.delta,
                             s.hydrostatic_correction ? ", Fourtakas et al. 2019 hydrostatic "
                                                        "correction"
                                                      : "")});
  }
  if (s.nu > 0.0) {
    t.push_back({"viscosity", fmt::format("Morris et al. 1997 laminar, nu = {:g} m^2/s", s.nu)});
  } else if (s.alpha > 0.0) {
    t.push_back({"artificial viscosity",
                 fmt::format("Monaghan, alpha = {:g} (nu ~ alpha h c0 / 8 = {:.3g} m^2/s)", s.alpha,
                             s.alpha * s.h * s.c0 / 8.0)});
  }
  if (s.acceleration.norm() > 0.0) {
    t.push_back({"body force", fmt::format("g + f = ({:g}, {:g}, {:g}) m/s^2", s.acceleration[0],
                                           s.acceleration[1], s.acceleration[2])});
  }
  if (scene.domain.has(BoundaryKind::wall)) t.push_back({"walls", wall_detail(scene, s)});
  if (!scene.bodies.empty()) {
    const std::string measured =
        scene.monitor.forces.empty() ? "none" : scene.monitor.forces.front();
    t.push_back({"bodies", fmt::format("{} circle(s) of boundary particles, {} rings, no-slip "
                                       "(Adami et al. 2012); force on {} by momentum exchange "
                                       "and by a surface integral of the interpolated stress",
                                       scene.bodies.size(), wall_layers(s), measured)});
  }
  if (scene.domain.has(BoundaryKind::inflow) || scene.domain.has(BoundaryKind::outflow)) {
    t.push_back({"open boundaries",
                 fmt::format("buffers of {} layers: inflow at the prescribed velocity, "
                             "pressure mirrored from the fluid; outflow velocity mirrored, "
                             "pressure by the outgoing plane-wave characteristic",
                             buffer_layers(s))});
  }
  if (scene.domain.has(BoundaryKind::exact)) {
    t.push_back({"exact boundary", "dummies carrying the exact velocity and pressure"});
  }
  if (scene.domain.has(BoundaryKind::periodic)) {
    t.push_back({"periodic boundaries", "images through the cell list"});
  }
  if (s.shifting) {
    t.push_back({"particle shifting",
                 fmt::format("Lind et al. 2012, A = {:g}, tangential on the free surface",
                             s.shifting_coefficient)});
  }
  t.push_back({"integrator", s.integrator == IntegratorKind::symplectic
                                 ? "kick-drift-kick (symplectic)"
                                 : "two-stage Verlet (seed §11.3.3), drift-kick-drift"});
  t.push_back({"neighbour search", fmt::format("cell-linked list, cells >= 2h (1 + {:g}), sorted "
                                               "by cell; OpenMP gather loops",
                                               s.skin)});
  return t;
}

}  // namespace parallax::sph
