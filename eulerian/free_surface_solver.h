#pragma once
// The eulerian solver on a scene with two phases (fluid.above, or a free_surface side): the
// liquid's volume fraction by geometric VOF and the variable-density projection (two_phase.h).
// solver.cpp hands it such scenes.
#include <memory>

#include "core/solver.h"

namespace parallax::eulerian {

// A scene the free-surface solver takes: the fluid above is given or a side is a free surface.
bool two_phase(const Scene& scene);
std::unique_ptr<Solver> make_free_surface_solver();

}  // namespace parallax::eulerian
