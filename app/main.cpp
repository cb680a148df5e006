// parallax: the command line. Thin: parses, dispatches, prints (DESIGN.md, "What users run").
// Arguments after a lone "--" go to PETSc: parallax run scene.yaml --solver eulerian --
// -ksp_monitor
#include <fmt/format.h>
#include <hdf5.h>
#include <petscsys.h>

#include <cstdio>
#include <cstdlib>

#include <string>
#include <vector>

#include "app/commands.h"
#include "core/errors.h"
#include "core/parallel.h"

namespace {

int dispatch(int argc, char** argv) {
  CLI::App app{"Parallax: one flow in the Eulerian, Lagrangian and SPH descriptions, side by side.",
               "parallax"};
  app.require_subcommand(1);
  app.set_version_flag("--version", PARALLAX_VERSION);
  std::vector<std::pair<CLI::App*, parallax::app::Command>> commands;
  using namespace parallax::app;
  for (auto add : {add_run, add_info, add_bench, add_report, add_spectra, add_sweep}) {
    const std::size_t before = app.get_subcommands({}).size();
    Command c = add(app);
    commands.emplace_back(app.get_subcommands({})[before], c);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 1;
  }
  for (auto& [sub, command] : commands) {
    if (sub->parsed()) return command();
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> ours;
  std::string petsc_options;
  bool after = false;
  for (int i = 0; i < argc; ++i) {
    if (!after && std::string(argv[i]) == "--") {
      after = true;
      continue;
    }
    if (after) {
      petsc_options += std::string(" ") + argv[i];
    } else {
      ours.push_back(argv[i]);
    }
  }
  int petsc_argc = 1;
  char** petsc_argv = argv;
  if (PetscInitialize(&petsc_argc, &petsc_argv, nullptr, nullptr) != 0) {
    fmt::print(stderr, "parallax: PETSc failed to start\n");
    return 2;
  }
  if (!petsc_options.empty()) PetscOptionsInsertString(nullptr, petsc_options.c_str());
  int code = 0;
  try {
    code = dispatch(static_cast<int>(ours.size()), ours.data());
  } catch (const parallax::InputError& e) {
    if (parallax::is_root()) fmt::print(stderr, "error: {}\n", e.what());
    code = 1;
  } catch (const std::exception& e) {
    if (parallax::is_root()) fmt::print(stderr, "error: {}\n", e.what());
    code = 2;
  }
  // After a write that failed (a full disk), HDF5 may still hold a file it could not close, and its
  // own shutdown inside MPI_Finalize then crashes closing it (HDF5 1.10.8, H5F__close_cb). Leave
  // without that shutdown: nothing is lost, since a checkpoint is renamed over the last one only
  // once complete, and the index of the fields lists only outputs that were written whole.
  if (code != 0 && H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE) > 0) {
    std::fflush(stdout);
    std::fflush(stderr);
    if (parallax::ranks() > 1) MPI_Abort(parallax::world(), code);
    std::_Exit(code);
  }
  PetscFinalize();
  return code;
}
