#pragma once
// The closed-form solution sampled where a viewer wants to see it: on a Cartesian grid of the box,
// or, for a free-surface Gerstner wave, on its label grid (the positions X(a, b, t) of the
// parcels).
#include "core/analytic/exact_flow.h"
#include "core/grid.h"
#include "core/solver.h"

namespace parallax {

class Output;
class TaylorGreen;

class ExactFields {
 public:
  ExactFields() = default;
  ExactFields(const Scene& scene, const Resolution& level);
  Diagnostics diagnostics(const ExactFlow& flow, double t) const;
  ResolutionInfo resolution() const;
  void write(Output& out, const ExactFlow& flow, double t) const;

 private:
  bool whole_half_periods(const TaylorGreen& tg) const;
  bool labels_ = false;  // a Gerstner wave with its free surface: sample on labels
  CartesianGrid grid_;   // the box, or the label rectangle (a, b)
  double density_ = 1.0;
};

}  // namespace parallax
