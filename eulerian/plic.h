#pragma once
// Piecewise-linear interface geometry in one cell (PLIC; Scardovelli & Zaleski 2000, J. Comput.
// Phys. 164:228, "Analytical relations connecting linear interfaces and volume fractions in
// rectangular grids"). The cell is mapped onto the unit cube; the liquid is the part of it below
// the plane m . x = alpha. A 2D cell is the unit square: m[2] = 0 (the formulas need no other
// case).
#include <array>

namespace parallax::eulerian::plic {

using Normal = std::array<double, 3>;

// The liquid's volume fraction of the unit cube below m . x = alpha, for any signs of m (m not
// zero). Exact to round-off, also for components of m much smaller than the others.
double volume(const Normal& m, double alpha);

// The plane constant alpha whose volume(m, alpha) is c, for 0 < c < 1: the inverse of volume().
double plane_constant(const Normal& m, double c);

// The liquid's volume within the slab lo <= x_axis <= hi of the unit cube, as a fraction of the
// whole cube (0 <= lo <= hi <= 1): the volume a flux through a face of the cell sweeps.
double slab_volume(const Normal& m, double alpha, int axis, double lo, double hi);

}  // namespace parallax::eulerian::plic
