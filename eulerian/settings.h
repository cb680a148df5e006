#pragma once
// The eulerian solver's scene options (solvers: eulerian: {...}) and the PETSc options a scene may
// pass to its linear solvers.
#include <string>
#include <utility>
#include <vector>

#include "core/options.h"
#include "core/scene.h"
#include "eulerian/poisson.h"

namespace parallax::eulerian {

OptionSchema option_schema();
// The scene's options of the eulerian solver (solvers: eulerian:), or the defaults.
Options scene_options(const Scene& scene);

struct Settings {
  PoissonMethod poisson = PoissonMethod::multigrid;
  bool poisson_auto = true;  // pressure_solver 'auto': multigrid, BoomerAMG with cut cells
  double divergence_tolerance = 1e-11;  // max of h |D u| / U after each projection
  double viscous_tolerance = 1e-10;     // relative residual of the Crank–Nicolson solve
  bool rotational = true;               // the rotational pressure update (- nu/2 D u*)
  std::vector<double> stretch;          // tanh stretching per axis (0: uniform)
  // A scene with bodies and a level given by `spacing`: cells of that size in the refined block
  // (default: around the bodies), growing by `growth` per cell away from it up to
  // max_spacing_ratio times the spacing.
  std::vector<double> refine_box;  // lo_x, lo_y, hi_x, hi_y
  double growth = 1.05, max_spacing_ratio = 4.0;
  double force_box_margin = 0.5;     // the momentum-balance box, in diameters beyond the body
  bool cut_cells = false;            // cut-cell fluxes in the projection (cut_flux.h)
  double cut_cell_merge = 0.3;       // cut cells less open than this are merged
  std::string petsc, petsc_viscous;  // PETSc options of the pressure and viscous solves
  static Settings from(const Options& options);
};

// PETSc options of a scene, inserted under a prefix for the lifetime of a solver (and removed
// after, so that another scene in the same process does not inherit them). An option given on the
// command line wins: the scene's value is then not inserted.
class ScopedPetscOptions {
 public:
  ScopedPetscOptions() = default;
  ScopedPetscOptions(const std::string& text, const std::string& prefix);
  ~ScopedPetscOptions();
  ScopedPetscOptions(ScopedPetscOptions&& other) noexcept;
  ScopedPetscOptions& operator=(ScopedPetscOptions&& other) noexcept;

 private:
  std::vector<std::string> inserted_;
};

}  // namespace parallax::eulerian
