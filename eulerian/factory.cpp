#include "eulerian/eulerian.h"

#include "eulerian/free_surface_solver.h"
#include "eulerian/solver.h"

namespace parallax {

namespace {

// One solver named "eulerian" for every scene: the single-phase projection (solver.h), or the
// two-phase volume of fluid (free_surface_solver.h) for a scene with a fluid above a free surface.
class Eulerian : public Solver {
 public:
  Eulerian()
      : single_(eulerian::make_solver()), free_surface_(eulerian::make_free_surface_solver()) {}

  std::string_view name() const override { return "eulerian"; }
  OptionSchema options() const override { return single_->options(); }
  Support supports(const Scene& s) const override { return pick(s).supports(s); }
  bool distributed(const Scene& s) const override { return pick(s).distributed(s); }
  Support accepts(const Scene& s, const Resolution& l) const override {
    return pick(s).accepts(s, l);
  }
  std::vector<Term> terms(const Scene& s) const override { return pick(s).terms(s); }
  std::vector<StabilityBound> bounds(const Scene& s, const Resolution& l) const override {
    return pick(s).bounds(s, l);
  }
  void start(const Scene& s, const Resolution& l) override {
    active_ = eulerian::two_phase(s) ? free_surface_.get() : single_.get();
    active_->start(s, l);
  }
  double time() const override { return active_->time(); }
  double stable_dt() const override { return active_->stable_dt(); }
  void advance(double dt) override { active_->advance(dt); }
  Diagnostics diagnostics() const override { return active_->diagnostics(); }
  void sample_velocity(std::span<const Vec> p, std::span<Vec> out) const override {
    active_->sample_velocity(p, out);
  }
  std::optional<std::array<Vec, 3>> staggering() const override { return active_->staggering(); }
  std::optional<double> surface_elevation(double x) const override {
    return active_->surface_elevation(x);
  }
  ResolutionInfo resolution() const override { return active_->resolution(); }
  Metrics metrics() const override { return active_->metrics(); }
  void write(Output& out) const override { active_->write(out); }
  void save(Checkpoint& c) const override { active_->save(c); }
  void load(const Checkpoint& c) override { active_->load(c); }

 private:
  const Solver& pick(const Scene& s) const {
    return eulerian::two_phase(s) ? *free_surface_ : *single_;
  }
  std::unique_ptr<Solver> single_, free_surface_;
  Solver* active_ = nullptr;
};

}  // namespace

std::unique_ptr<Solver> make_eulerian_solver() {
  return std::make_unique<Eulerian>();
}

}  // namespace parallax
