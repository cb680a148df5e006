#pragma once
// The pressure multiplier against the exact pressure: Gerstner's p(b) = -rho g b + (rho g k A^2/2)
// (e^{2kb} - 1), constant along every label row (isobars; seed notes §10.1), and Taylor–Green's
// p(x, t) with the mean removed (a fully periodic pressure is defined up to a constant).
//   pressure_error_l2_native relative L2 error over the Gauss points of the label grid;
//   isobar_deviation_max    Gerstner: max over label rows b = const of (max p - min p) / (rho g A).
#include "core/solver.h"
#include "lagrangian/label_flow.h"
#include "lagrangian/label_state.h"

namespace parallax::lagrangian {

// `rho_g` = density times gravity: the pressure is the multiplier plus rho g . X (gravity.cpp).
void add_pressure_metrics(Metrics& m, const LabelGrid& grid, const LabelFlow& flow,
                          const LabelState& s, const Vec& rho_g);

}  // namespace parallax::lagrangian
