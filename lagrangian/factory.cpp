// The lagrangian solver seen by the run loop: one of two schemes per scene
// (`solvers: lagrangian: scheme`), q2 (label_solver.h) or spectral (spectral_solver.h).
#include <fmt/format.h>

#include "core/errors.h"
#include "lagrangian/label_solver.h"
#include "lagrangian/lagrangian.h"
#include "lagrangian/lagrangian_solver.h"
#include "lagrangian/spectral_solver.h"

namespace parallax::lagrangian {

namespace {

class SchemeSolver : public Solver {
 public:
  SchemeSolver() : spectral_(schema()) {}

  std::string_view name() const override { return "lagrangian"; }
  OptionSchema options() const override { return schema(); }
  Support supports(const Scene& s) const override { return pick(s).supports(s); }
  bool distributed(const Scene& s) const override { return pick(s).distributed(s); }
  std::vector<Term> terms(const Scene& s) const override { return pick(s).terms(s); }
  std::vector<StabilityBound> bounds(const Scene& s, const Resolution& l) const override {
    return pick(s).bounds(s, l);
  }
  void start(const Scene& s, const Resolution& l) override {
    impl_ = &pick(s);
    impl_->start(s, l);
  }
  double time() const override { return impl().time(); }
  double stable_dt() const override { return impl().stable_dt(); }
  void advance(double dt) override { impl().advance(dt); }
  Diagnostics diagnostics() const override { return impl().diagnostics(); }
  void sample_velocity(std::span<const Vec> p, std::span<Vec> out) const override {
    impl().sample_velocity(p, out);
  }
  std::optional<double> surface_elevation(double x) const override {
    return impl().surface_elevation(x);
  }
  ResolutionInfo resolution() const override { return impl().resolution(); }
  Metrics metrics() const override { return impl().metrics(); }
  void write(Output& out) const override { impl().write(out); }
  void save(Checkpoint& c) const override { impl().save(c); }
  void load(const Checkpoint& c) override { impl().load(c); }

 private:
  OptionSchema schema() const {
    OptionSchema s = q2_.options();
    s.insert(s.begin(),
             {"scheme",
              OptionKind::choice,
              std::string("q2"),
              "q2: Q2 positions, Taylor–Hood pressure, RATTLE (any label scene, MPI); spectral: "
              "Fourier x Chebyshev labels holding J and the Cauchy invariant per cell (inviscid "
              "waves, one rank)",
              {"q2", "spectral"},
              {},
              {}});
    s.insert(s.begin() + 1,
             {"grid_scale_limit",
              OptionKind::number,
              kResolvedGridScalePower,
              "scheme spectral: the run stops (status unstable) when the highest Fourier mode in a "
              "holds more than this share of the node velocities' power",
              {},
              0.0,
              1.0});
    s.insert(s.begin() + 2,
             {"rows",
              OptionKind::choice,
              std::string("legendre"),
              "scheme spectral: where in b the interior equations hold, the Chebyshev–Gauss or the "
              "Legendre–Gauss points between the Chebyshev–Lobatto nodes",
              {"chebyshev", "legendre"},
              {},
              {}});
    s.insert(s.begin() + 3,
             {"dealias",
              OptionKind::boolean,
              true,
              "scheme spectral: form the products along a on 3/2 as many points and project them "
              "back onto the na Fourier modes (no aliasing), instead of at the nodes",
              {},
              {},
              {}});
    return s;
  }
  Solver& pick(const Scene& s) const {
    const Options o = scene_options(s, schema());
    if (o.text("scheme") == "spectral") return spectral_;
    return q2_;
  }
  Solver& impl() const {
    if (!impl_) throw SolverFailure("the lagrangian solver was used before start");
    return *impl_;
  }

  mutable LabelSolver q2_;
  mutable SpectralLabelSolver spectral_;
  Solver* impl_ = nullptr;
};

}  // namespace

std::unique_ptr<Solver> make_solver() {
  return std::make_unique<SchemeSolver>();
}

}  // namespace parallax::lagrangian

namespace parallax {

std::unique_ptr<Solver> make_lagrangian_solver() {
  return lagrangian::make_solver();
}

}  // namespace parallax
