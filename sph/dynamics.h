#pragma once
// The right-hand sides the integrators call, each a short list of named stages:
//   momentum:   equation of state -> open-boundary buffers (sph/open_boundaries.h) -> wall
//               dummies (Adami extrapolation, or the exact solution on `exact` sides) ->
//               momentum sweep: F = du/dt (and the measured body's force) -> buffers' F = 0;
//   continuity: wall velocities -> hydrostatic density -> continuity sweep: D = drho/dt ->
//               buffers' D = 0;
//   regularise: particle shifting, when the scene asks for it (a null object otherwise); with
//               the two-stage Verlet its concentration sums come from the continuity sweep.
// Every stage works on the System's current positions, velocities, densities and time.
#include <memory>

#include "core/scene.h"
#include "sph/interactions.h"
#include "sph/open_boundaries.h"
#include "sph/shifting.h"
#include "sph/system.h"
#include "sph/walls.h"

namespace parallax::sph {

class Dynamics {
 public:
  // `open`: the scene's open boundaries, or null without (not owned).
  Dynamics(const Scene& scene, const Settings& settings, const OpenBoundaries* open = nullptr);
  void momentum(System& s) const;
  void continuity(System& s) const;
  void regularise(System& s, double dt) const;
  // Walls brought to the current time without a momentum sweep (diagnostics, sampling).
  void walls(System& s) const;
  const Interactions& interactions() const { return *interactions_; }

 private:
  std::unique_ptr<Interactions> interactions_;
  ExactWalls exact_;
  std::unique_ptr<Shifting> shifting_;  // null: no shifting
  // Shifting's sums taken in the continuity sweep: the two-stage Verlet's continuity sweep sees
  // the step's final positions, where the shift is taken.
  bool fused_sums_ = false;
  const OpenBoundaries* open_ = nullptr;
};

}  // namespace parallax::sph
