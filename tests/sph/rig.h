#pragma once
// Builds SPH systems from small scene texts for the unit tests: a rig holds the scene, the
// resolved settings, the particle system and its right-hand sides, set up as the solver does.
#include <memory>
#include <string>

#include "core/scene.h"
#include "sph/dynamics.h"
#include "sph/setup.h"
#include "sph/system.h"
#include "sph/walls.h"
#include "validation/registry.h"

namespace parallax::sph::test {

struct Rig {
  Scene scene;
  Settings settings;
  std::unique_ptr<System> system;
  std::unique_ptr<Dynamics> dynamics;
};

inline Rig make_rig(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  Rig r;
  r.scene = parse_scene(yaml, "test.yaml", overrides, solver_schemas());
  r.settings = resolve_settings(r.scene, r.scene.level("sph", 0));
  r.system = make_system(r.settings, particle_region(r.scene, r.settings));
  build_walls(r.scene, r.settings, r.system->walls);
  r.system->sort_walls();
  place_fluid(r.scene, *r.system);
  r.system->sort_fluid();
  r.dynamics = std::make_unique<Dynamics>(r.scene, r.settings);
  return r;
}

// A periodic unit box of fluid at rest (a Taylor–Green scene with a vanishing vortex).
inline std::string periodic_box(int n, double velocity = 1.0) {
  return "name: box\nfluid: {density: 1.0, viscosity: 0.01}\n"
         "domain: {box: [[0, 0], [1, 1]], left: periodic, right: periodic, bottom: periodic, "
         "top: periodic}\n"
         "initial: {taylor_green: {velocity: " +
         std::to_string(velocity) + "}}\ntime: {end: 1.0}\nsolvers: {sph: {levels: [{cells: [" +
         std::to_string(n) + ", " + std::to_string(n) + "]}]}}\n";
}

}  // namespace parallax::sph::test
