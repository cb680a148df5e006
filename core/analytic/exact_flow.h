#pragma once
// Flows with a closed-form solution. The exact solver evaluates them; the other solvers use them
// for exact boundary values (inflow, the Gerstner window) and for their error metrics.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "core/scene.h"
#include "core/vec.h"

namespace parallax {

class ExactFlow {
 public:
  virtual ~ExactFlow() = default;
  virtual Vec velocity(const Vec& x, double t) const = 0;
  // Gauge pressure p - p_atm (Pa).
  virtual double pressure(const Vec& x, double t) const = 0;
  // Whether x lies in the fluid at time t (free-surface flows are not the whole box).
  virtual bool in_fluid(const Vec& x, double t) const { return true; }
  // Which solution, with its parameters (`parallax info` prints it for the exact solver).
  virtual std::string describe() const = 0;
};

// The exact flow of a scene's initial state, or nullptr when it has none.
std::unique_ptr<ExactFlow> make_exact_flow(const Scene& scene);

}  // namespace parallax
