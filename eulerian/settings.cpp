#include "eulerian/settings.h"

#include <fmt/format.h>
#include <petscsys.h>

#include <sstream>

#include "core/errors.h"

namespace parallax::eulerian {

OptionSchema option_schema() {
  return {
      {"pressure_solver",
       OptionKind::choice,
       std::string("auto"),
       "pressure Poisson solve: CG + matrix-free geometric multigrid, CG + PETSc PCMG, CG + "
       "hypre BoomerAMG, or FFT (boxes periodic in every direction); auto: multigrid, or "
       "BoomerAMG on the assembled operator of cut_cells (the only one that takes it)",
       {"auto", "multigrid", "pcmg", "boomeramg", "fft"}},
      {"divergence_tolerance",
       OptionKind::number,
       1e-11,
       "the Poisson solve stops when the divergence after projection, max h |div u| / U, is below "
       "this",
       {},
       1e-16,
       1e-3},
      {"viscous_tolerance",
       OptionKind::number,
       1e-10,
       "relative residual of the Crank–Nicolson viscous solve",
       {},
       1e-16,
       1e-3},
      {"pressure_update",
       OptionKind::choice,
       std::string("rotational"),
       "incremental pressure update: rotational (p += phi - nu/2 div u*) or standard (p += phi)",
       {"rotational", "standard"}},
      {"stretch", OptionKind::numbers, std::vector<double>{},
       "tanh stretching per axis, clustering cells at both ends (0 or absent: uniform)"},
      {"refine_box", OptionKind::numbers, std::vector<double>{},
       "with bodies and a level's spacing: the block [lo_x, lo_y, hi_x, hi_y] of cells of that "
       "size (default: 2 radii upstream, 6 downstream, across symmetric about the body to the "
       "nearer "
       "side of the box, at most 4 diameters)"},
      {"growth",
       OptionKind::number,
       1.05,
       "with bodies: the ratio of neighbouring cell sizes away from the refined block",
       {},
       1.0,
       1.3},
      {"max_spacing_ratio",
       OptionKind::number,
       4.0,
       "with bodies: the largest cell over the refined block's spacing",
       {},
       1.0,
       100.0},
      {"force_box_margin",
       OptionKind::number,
       0.5,
       "the momentum-balance box for forces reaches this many diameters beyond the body",
       {},
       0.1,
       10.0},
      {"cut_cells", OptionKind::boolean, false,
       "with bodies: the projection's fluxes through the faces a body cuts are integrals over "
       "their open part (cut_flux.h; CG + BoomerAMG) instead of the staircase's"},
      {"cut_cell_merge",
       OptionKind::number,
       0.3,
       "with cut_cells: a cut cell whose open perimeter is below this fraction shares the flux "
       "balance and pressure of its most open neighbour",
       {},
       0.0,
       0.9},
      {"petsc", OptionKind::text, std::string(""),
       "PETSc options of the pressure solve, without prefix: \"-ksp_type cg -pc_type hypre\" "
       "(the command line's -pressure_... options win)"},
      {"petsc_viscous", OptionKind::text, std::string(""),
       "PETSc options of the viscous solve, without prefix (command line: -viscous_...)"},
  };
}

Settings Settings::from(const Options& o) {
  Settings s;
  const std::string& p = o.text("pressure_solver");
  s.poisson = p == "fft"         ? PoissonMethod::fft
              : p == "boomeramg" ? PoissonMethod::boomeramg
              : p == "pcmg"      ? PoissonMethod::pcmg
                                 : PoissonMethod::multigrid;
  s.poisson_auto = p == "auto";
  s.divergence_tolerance = o.number("divergence_tolerance");
  s.viscous_tolerance = o.number("viscous_tolerance");
  s.rotational = o.text("pressure_update") == "rotational";
  s.stretch = o.numbers("stretch");
  s.refine_box = o.numbers("refine_box");
  s.growth = o.number("growth");
  s.max_spacing_ratio = o.number("max_spacing_ratio");
  s.force_box_margin = o.number("force_box_margin");
  s.cut_cells = o.flag("cut_cells");
  s.cut_cell_merge = o.number("cut_cell_merge");
  s.petsc = o.text("petsc");
  s.petsc_viscous = o.text("petsc_viscous");
  return s;
}

namespace {

bool is_name(const std::string& token) {
  return token.size() > 1 && token[0] == '-' && std::isalpha(static_cast<unsigned char>(token[1]));
}

}  // namespace

ScopedPetscOptions::ScopedPetscOptions(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (!is_name(tokens[i])) {
      throw InputError(
          fmt::format("PETSc options '{}': '{}' is not an option name", text, tokens[i]));
    }
    const std::string name = "-" + prefix + tokens[i].substr(1);
    std::string value;
    if (i + 1 < tokens.size() && !is_name(tokens[i + 1])) value = tokens[++i];
    PetscBool set = PETSC_FALSE;
    PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set);
    if (set) continue;
    PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str());
    inserted_.push_back(name);
  }
}

ScopedPetscOptions::~ScopedPetscOptions() {
  for (const auto& name : inserted_) PetscOptionsClearValue(nullptr, name.c_str());
}

ScopedPetscOptions::ScopedPetscOptions(ScopedPetscOptions&& other) noexcept
    : inserted_(std::move(other.inserted_)) {
  other.inserted_.clear();
}

ScopedPetscOptions& ScopedPetscOptions::operator=(ScopedPetscOptions&& other) noexcept {
  if (this != &other) {
    for (const auto& name : inserted_) PetscOptionsClearValue(nullptr, name.c_str());
    inserted_ = std::move(other.inserted_);
    other.inserted_.clear();
  }
  return *this;
}

Options scene_options(const Scene& scene) {
  if (const SolverBlock* block = scene.solver("eulerian")) return block->options;
  return default_options(option_schema());
}

}  // namespace parallax::eulerian
