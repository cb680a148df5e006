#pragma once
// Inflow and outflow sides as buffers of particles (Lastiwka, Basa & Quinlan 2009; Federico et
// al. 2012; Tafuni et al. 2018, the DualSPHysics inlet/outlet). Each open side has a buffer
// `buffer_layers` deep beyond its face, on the fluid's lattice, whose particles live in the fluid
// arrays with zone = 1 + the side's index (0: fluid) and take part in every sweep as neighbours.
// Their state is prescribed before each momentum sweep, from the fluid at the mirror point
// x_m = x - 2 ((x - x_face) . n) n:
//   inflow:  u = the scene's profile (uniform | parabolic, times its sine modulation), p = p(x_m)
//            (zero normal gradient); a buffer particle that crosses the face becomes fluid and a
//            new one takes its place at the buffer's back (x - depth n_in);
//   outflow: u = u(x_m) (zero gradient); one uniform pressure, the outgoing plane-wave
//            characteristic carried out and the incoming one set to its reference (Thompson
//            1987; Giles 1990 for the mean; the idea of Negi et al. 2020's J3 = 0):
//              p_b = (1/2) [ <p(x_m)> + rho0 c0 (<u_n(x_m)> - U_in) ],
//            <> the mean over the side's buffer, U_in the inflow's mean normal velocity (the
//            incompressible flux through the channel: what is left of <u_n> - U_in is acoustic). A
//            plane wave leaving through the side, p' = rho0 c0 u', passes with p_b = p'; at rest
//            p_b = 0, the reference. Without an inflow side p_b = 0 (a pressure outlet,
//            reflecting). A fluid particle that crosses the face joins the buffer (counted in
//            particles_outflow), and is removed once beyond its back, never counted as lost.
// The buffers' rates are zeroed after each sweep, so the integrators move them at the prescribed
// velocity. A fluid particle pushed back through an inflow face (near a wall, where the profile is
// slow) joins that buffer (zone -(1 + side): it gets no replacement when it crosses back),
// counted in particles_backflow. Mass balance, exact:
//   fluid now = fluid at t = 0 + particles_inflow - particles_outflow - particles_backflow - lost.
#include <vector>

#include "core/checkpoint.h"
#include "core/scene.h"
#include "core/solver.h"
#include "sph/interactions.h"
#include "sph/system.h"

namespace parallax::sph {

// The inflow velocity of side `side` (an inflow side) at x and t: the scene's profile, uniform or
// parabolic across the box, times its sine modulation, along the inward normal.
Vec inflow_profile(const Scene& scene, int side, const Vec& x, double t);

class OpenBoundaries {
 public:
  OpenBoundaries(const Scene& scene, const Settings& settings);
  bool empty() const { return sides_.empty(); }

  // Appends the buffers' particles at t = 0 (at rest; prescribe sets their state) and the zone
  // column (fluid.extra["zone"]).
  void place(System& s);
  // After a drift: fluid particles into outflow buffers, inflow buffer particles into the fluid
  // (with their replacements), removals. Returns whether particles were added or removed.
  bool exchange(System& s);
  // After the equation of state, before a momentum sweep: the buffers' velocity and pressure.
  void prescribe(System& s, const Interactions& interactions) const;
  // After a sweep: the buffers' F (momentum) or D (continuity) set to zero.
  void clear_forces(System& s) const;
  void clear_density_rates(System& s) const;

  // The fluid particles (zone 0) in the system.
  long fluid_count(const System& s) const;
  void add_metrics(const System& s, Metrics& m) const;
  void add_diagnostics(const System& s, std::vector<std::pair<std::string, double>>& d) const;
  void save(Checkpoint& c) const;
  void load(const Checkpoint& c);

 private:
  struct OpenSide {
    int side = 0, axis = 0;
    double face = 0.0, inward = 1.0;  // face coordinate; +1: the fluid lies at larger coordinate
    const Boundary* boundary = nullptr;
    bool inflow() const { return boundary->kind == BoundaryKind::inflow; }
  };

  const Scene& scene_;
  Settings settings_;
  std::vector<OpenSide> sides_;
  double depth_ = 0.0;  // buffer depth, buffer_layers dx
  long inflow_ = 0, outflow_ = 0, backflow_ = 0, removed_ = 0, next_id_ = 0;
  // Outflow particles beyond the buffer wait, at rest, in this zone for removal in batches.
  static constexpr int retired = 1000;
  static constexpr long retire_batch = 64;
  long retired_ = 0;
};

}  // namespace parallax::sph
