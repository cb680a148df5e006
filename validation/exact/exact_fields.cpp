#include "validation/exact/exact_fields.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/analytic/gerstner.h"
#include "core/analytic/taylor_green.h"
#include "core/errors.h"
#include "core/output.h"
#include "core/parallel.h"

namespace parallax {

namespace {

// Rank 0 holds the whole sampled field; the other ranks take part in the collective writes empty.
Block root_block(const std::array<long, 3>& n) {
  Block b = Block::whole(n);
  if (!is_root()) b.count = {0, 0, 0};
  return b;
}

}  // namespace

// The box spans whole half-wavelengths pi/k in x and y: then the mean of |u|^2 over it is
// U^2 F^2 / 2 and TaylorGreen::kinetic_energy is exact.
bool ExactFields::whole_half_periods(const TaylorGreen& tg) const {
  for (int a = 0; a < 2; ++a) {
    const double n = (grid_.hi()[a] - grid_.lo()[a]) * tg.wavenumber() / std::numbers::pi;
    if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n) || std::round(n) < 1) return false;
  }
  return true;
}

ExactFields::ExactFields(const Scene& scene, const Resolution& level)
    : labels_(scene.initial_as<GerstnerState>() && scene.domain.has(BoundaryKind::free_surface)),
      density_(scene.fluid.density) {
  Vec lo = scene.domain.lo, hi = scene.domain.hi;
  if (labels_) hi[1] = 0.0;  // labels b from the bottom line up to the surface b = 0
  if (labels_ && lo[1] >= 0.0) {
    throw InputError(
        fmt::format("{}: a Gerstner wave's labels lie below the surface b = 0; the box "
                    "must reach below y = 0",
                    scene.file));
  }
  grid_ = CartesianGrid::uniform(scene.domain.dim, lo, hi, scene.cells(level));
}

Diagnostics ExactFields::diagnostics(const ExactFlow& flow, double t) const {
  double energy = 0.0, umax = 0.0;
  const auto* wave = labels_ ? dynamic_cast<const Gerstner*>(&flow) : nullptr;
  for (int j = 0; j < grid_.cells(1); ++j) {
    for (int i = 0; i < grid_.cells(0); ++i) {
      const double a = grid_.centre(0, i), b = grid_.centre(1, j);
      const double area = grid_.width(0, i) * grid_.width(1, j);
      Vec u;
      double weight = area;
      if (wave) {
        u = wave->label_velocity(a, b, t);
        weight *= wave->jacobian(b);  // dx dy = J da db
      } else {
        const Vec x(a, b, 0.0);
        if (!flow.in_fluid(x, t)) continue;
        u = flow.velocity(x, t);
      }
      energy += 0.5 * density_ * u.squaredNorm() * weight;
      umax = std::max(umax, u.norm());
    }
  }
  // The closed forms where there are: the cell-centre quadrature above (exact for neither) is 0.4 %
  // off on a Gerstner wave at 32^2, and samples the peak speed half a cell inside.
  if (wave) {
    energy = wave->kinetic_energy(grid_.hi()[0] - grid_.lo()[0], grid_.lo()[1]);
    umax = wave->omega() * wave->amplitude();  // at the surface b = 0
  } else if (const auto* tg = dynamic_cast<const TaylorGreen*>(&flow);
             tg && grid_.dim() == 2 && whole_half_periods(*tg)) {
    energy =
        tg->kinetic_energy((grid_.hi()[0] - grid_.lo()[0]) * (grid_.hi()[1] - grid_.lo()[1]), t);
    umax = tg->peak_speed(t);
  }
  return {energy, {{"max_velocity", umax}}};
}

ResolutionInfo ExactFields::resolution() const {
  ResolutionInfo r;
  for (int a = 0; a < grid_.dim(); ++a) r.cells.push_back(grid_.cells(a));
  r.unknowns = static_cast<long>(grid_.cell_count());
  r.h = grid_.min_width();
  return r;
}

void ExactFields::write(Output& out, const ExactFlow& flow, double t) const {
  if (!labels_) {
    const std::array<long, 3> n{grid_.cells(0), grid_.cells(1), 1};
    std::vector<double> velocity, pressure;
    if (is_root()) {
      for (int j = 0; j < n[1]; ++j) {
        for (int i = 0; i < n[0]; ++i) {
          const Vec x(grid_.centre(0, i), grid_.centre(1, j), 0.0);
          const bool wet = flow.in_fluid(x, t);
          const Vec u = wet ? flow.velocity(x, t) : Vec::Zero();
          velocity.insert(velocity.end(), {u[0], u[1], u[2]});
          pressure.push_back(wet ? flow.pressure(x, t) : 0.0);
        }
      }
    }
    const FieldView fields[] = {{"velocity", Centering::cell, 3, velocity},
                                {"pressure", Centering::cell, 1, pressure}};
    out.cartesian("exact", grid_, root_block(n), fields);
    return;
  }
  const auto& wave = dynamic_cast<const Gerstner&>(flow);
  const std::array<long, 3> n{grid_.cells(0) + 1, grid_.cells(1) + 1, 1};
  std::vector<double> xyz, velocity, pressure, jacobian, vorticity;
  if (is_root()) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        const double a = grid_.face(0, i), b = grid_.face(1, j);
        const Vec x = wave.position(a, b, t), u = wave.label_velocity(a, b, t);
        xyz.insert(xyz.end(), {x[0], x[1], 0.0});
        velocity.insert(velocity.end(), {u[0], u[1], 0.0});
        pressure.push_back(wave.label_pressure(b));
        jacobian.push_back(wave.jacobian(b));
        vorticity.push_back(wave.vorticity(b));
      }
    }
  }
  const FieldView fields[] = {{"velocity", Centering::node, 3, velocity},
                              {"pressure", Centering::node, 1, pressure},
                              {"jacobian", Centering::node, 1, jacobian},
                              {"vorticity", Centering::node, 1, vorticity}};
  out.curvilinear("exact", root_block(n), xyz, fields);
}

}  // namespace parallax
