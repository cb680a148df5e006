#pragma once
// Field output of the eulerian solver: on its Cartesian grid, cell-centred, each rank its block of
// cells: velocity (the average of the two faces of each component), pressure (rho p, Pa) and
// vorticity (the curl averaged from the cell's edges); with `fraction` (a global vector on the
// cells' ownership, vof.h) also the liquid's volume fraction.
#include "core/output.h"
#include "eulerian/layout.h"

namespace parallax::eulerian {

void write_fields(Output& out, const Layout& layout, PetscVec u_local, PetscVec pressure,
                  double density, PetscVec fraction = nullptr);

}  // namespace parallax::eulerian
