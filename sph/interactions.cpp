#include "sph/interactions.h"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/parallel.h"
#include "sph/continuity.h"
#include "sph/interpolation.h"
#include "sph/momentum.h"
#include "sph/shifting_sums.h"
#include "sph/sweep.h"
#include "sph/vorticity.h"
#include "sph/wall_pressure.h"

namespace parallax::sph {

namespace {

using ViscosityModel = std::variant<NoViscosity, ArtificialViscosity, LaminarViscosity>;
using DiffusionModel = std::variant<NoDiffusion, DeltaSph>;

ViscosityModel viscosity_model(const Settings& s) {
  const double eta2 = 0.01 * s.h * s.h;
  if (s.nu > 0.0) return LaminarViscosity{s.nu};
  if (s.alpha > 0.0) return ArtificialViscosity{2.0 * s.alpha * s.c0 * s.h, eta2};
  return NoViscosity{};
}

DiffusionModel diffusion_model(const Settings& s) {
  if (s.delta > 0.0) return DeltaSph{2.0 * s.delta * s.h * s.c0};
  return NoDiffusion{};
}

// Wraps a point into the periodic box; false when it lies outside the particle region.
bool into_region(const System& s, double* x) {
  for (int a = 0; a < s.dim(); ++a) {
    const double lo = s.region_lo()[a], hi = s.region_hi()[a];
    if (s.periodic(a)) {
      x[a] = lo + std::fmod(std::fmod(x[a] - lo, hi - lo) + (hi - lo), hi - lo);
    } else if (x[a] < lo || x[a] > hi) {
      return false;
    }
  }
  return true;
}

template <class K>
class KernelInteractions final : public Interactions {
 public:
  static constexpr int D = K::dim;

  explicit KernelInteractions(const Settings& s)
      : kernel_(s.h), viscosity_(viscosity_model(s)), diffusion_(diffusion_model(s)) {
    for (int d = 0; d < 3; ++d) accel_[d] = s.acceleration[d];
  }

  void wall_pressure(System& s) const override {
    if (!s.has_walls()) return;
    WallPressureSweep<K> body(kernel_, s.eos, s.fluid, s.walls, accel_);
    const Sources targets = s.wall_sources(), fluid = s.fluid_sources();
    sweep<D>(s.grid, targets, fluid, nullptr, body);
  }

  double momentum(System& s) const override {
    double pairs = 0.0;
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          const double p_ref = s.settings.outflow_pressure;
          if (s.fluid.measure_body && s.settings.tensile_control) {
            MomentumSweep<K, V, true, true> body(kernel_, v, s.fluid, s.walls, accel_, p_ref);
            pairs = run(s, body);
          } else if (s.fluid.measure_body) {
            MomentumSweep<K, V, true> body(kernel_, v, s.fluid, s.walls, accel_, p_ref);
            pairs = run(s, body);
          } else if (s.settings.tensile_control) {
            MomentumSweep<K, V, false, true> body(kernel_, v, s.fluid, s.walls, accel_);
            pairs = run(s, body);
          } else {
            MomentumSweep<K, V> body(kernel_, v, s.fluid, s.walls, accel_);
            pairs = run(s, body);
          }
        },
        viscosity_);
    return pairs;
  }

  void continuity(System& s, bool concentration) const override {
    std::visit(
        [&](const auto& model) {
          using M = std::decay_t<decltype(model)>;
          if (concentration) {
            ContinuitySweep<K, M, true> body(kernel_, model, s.fluid, s.walls);
            run(s, body);
          } else {
            ContinuitySweep<K, M> body(kernel_, model, s.fluid, s.walls);
            run(s, body);
          }
        },
        diffusion_);
  }

  void concentration(System& s) const override {
    ConcentrationSweep<K> body(kernel_, s.fluid, s.walls);
    run(s, body);
  }

  double enstrophy(System& s) const override {
    std::vector<double> w2(static_cast<std::size_t>(s.fluid.size()));
    VorticitySweep<K> body(kernel_, s.fluid, s.walls, w2.data());
    const Sources fluid = s.fluid_sources();
    sweep<D>(s.grid, fluid, fluid, nullptr, body);
    double z = 0.0, volume = 0.0;
    for (long a = 0; a < s.fluid.size(); ++a) {
      z += s.fluid.volume[a] * w2[static_cast<std::size_t>(a)];
      volume += s.fluid.volume[a];
    }
    return 0.5 * sum_all(z) / sum_all(volume);
  }

  void velocity_at(const System& s, std::span<const Vec> points,
                   std::span<Vec> out) const override {
    const ShepardVelocity<K> body(kernel_, s.fluid, s.walls);
    const Sources fluid = s.fluid_sources(), walls = s.wall_sources();
    const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 16) if (n >= 64)
    for (long i = 0; i < n; ++i) {
      double x[3] = {points[i][0], points[i][1], points[i][2]};
      out[i] = Vec::Constant(NAN);
      if (!into_region(s, x)) continue;
      const auto acc = gather_at<D>(s.grid, x, fluid, s.has_walls() ? &walls : nullptr, body);
      if (!(acc.wf > 0.0)) continue;
      out[i] = Vec::Zero();
      for (int d = 0; d < D; ++d) out[i][d] = acc.u[d] / acc.w;
    }
  }

  void fluid_state_at(const System& s, std::span<const Vec> points,
                      std::span<PointState> out) const override {
    const auto zone = s.fluid.extra.find("zone");
    const FluidState<K> body(kernel_, s.fluid,
                             zone == s.fluid.extra.end() ? nullptr : zone->second.data());
    const Sources fluid = s.fluid_sources();
    const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 16) if (n >= 64)
    for (long i = 0; i < n; ++i) {
      double x[3] = {points[i][0], points[i][1], points[i][2]};
      PointState& o = out[i];
      o = PointState{0.0, NAN, Vec::Constant(NAN)};
      if (!into_region(s, x)) continue;
      const auto acc = gather_at<D>(s.grid, x, fluid, nullptr, body);
      if (!(acc.w > 0.0)) continue;
      o.weight = acc.w;
      o.p = acc.p / acc.w;
      o.u = Vec::Zero();
      for (int d = 0; d < D; ++d) o.u[d] = acc.u[d] / acc.w;
    }
  }

  double fluid_fraction(const System& s, const Vec& point) const override {
    double x[3] = {point[0], point[1], point[2]};
    if (!into_region(s, x)) return 0.0;
    const FluidFraction<K> body(kernel_, s.fluid);
    const Sources fluid = s.fluid_sources();
    return gather_at<D>(s.grid, x, fluid, nullptr, body).c;
  }

 private:
  template <class Body>
  double run(System& s, Body& body) const {
    const Sources fluid = s.fluid_sources(), walls = s.wall_sources();
    return sweep<D>(s.grid, fluid, fluid, s.has_walls() ? &walls : nullptr, body);
  }

  K kernel_;
  ViscosityModel viscosity_;
  DiffusionModel diffusion_;
  double accel_[3];
};

template <class Shape>
std::unique_ptr<Interactions> for_dimension(const Settings& s) {
  if (s.dim == 3) return std::make_unique<KernelInteractions<Kernel<Shape, 3>>>(s);
  return std::make_unique<KernelInteractions<Kernel<Shape, 2>>>(s);
}

}  // namespace

std::unique_ptr<Interactions> make_interactions(const Settings& s) {
  switch (s.kernel) {
    case KernelKind::cubic_spline:
      return for_dimension<CubicSpline>(s);
    case KernelKind::wendland_c4:
      return for_dimension<WendlandC4>(s);
    default:
      return for_dimension<WendlandC2>(s);
  }
}

}  // namespace parallax::sph
