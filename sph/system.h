#pragma once
// The particle system of one run: fluid particles, wall dummies, the cell grid and their cell
// lists, the time, and what leaves. The per-particle updates between sweeps live here:
//   equation of state before a momentum sweep (p, p/rho^2, 1/rho, V = m/rho),
//   the hydrostatic density rho_H before a continuity sweep (Fourtakas' correction),
//   after every drift: particles outside the particle region are lost (counted, removed; more
//   than 1 % stops the run), and the cell lists are rebuilt once a particle has moved more than
//   half the skin since the last build (positions are wrapped into periodic boxes then).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/vec.h"
#include "sph/cell_grid.h"
#include "sph/eos.h"
#include "sph/particles.h"
#include "sph/settings.h"
#include "sph/sweep.h"
#include "sph/system_limits.h"

namespace parallax::sph {

// The maxima the time step depends on, taken in the last per-particle loop of each step.
struct StepMaxima {
  double speed2 = 0.0, force2 = 0.0, rho = 0.0;
};

// Wall-clock seconds by kind of work, and the work done.
struct Profile {
  double neighbours = 0.0, interactions = 0.0, integration = 0.0;
  double buffers = 0.0;  // open boundaries: exchange, mirror states (sph/open_boundaries.h)
  double forces = 0.0;   // the bodies' surface integrals and crossing checks
  long sorts = 0, sweeps = 0;
  double pairs = 0.0;    // neighbour pairs inside the support, counted by momentum sweeps
  double targets = 0.0;  // particles those sweeps ran over
};

class System {
 public:
  System(const Settings& settings, const Vec& region_lo, const Vec& region_hi,
         std::array<bool, 3> periodic);

  Settings settings;
  Tait eos;
  FluidParticles fluid;
  WallParticles walls;
  CellGrid grid;
  CellList fluid_cells, wall_cells;
  double time = 0.0;
  long initial_count = 0, lost = 0;
  // Where the lost particles went: beyond the lower and upper bound of each axis (x-, x+, y-,
  // y+, z-, z+), and with a position that is not finite.
  std::array<long, 6> lost_beyond{};
  long lost_non_finite = 0;
  // Of the lost, those that left beyond a side while at (or within a kernel support below) the
  // top of an open box: a splash out over the top of a wall.
  long splashed_out = 0;
  Vec hydrostatic_origin = Vec::Zero();  // where rho_H = rho0 (the top of the fluid at rest)
  Profile profile;
  StepMaxima maxima;
  // Run after every drift, before the lost particles and the cell lists are seen to: the open
  // boundaries' exchange, the bodies' crossing check (sph/open_boundaries.h, sph/body_forces.h).
  // Each returns whether it added or removed particles (the lists are then rebuilt).
  std::vector<std::function<bool(System&)>> drift_hooks;
  // The force the fluid exerts on the measured body (momentum exchange) at the last momentum
  // sweep, and that sweep's time.
  Vec body_force = Vec::Zero();
  double body_force_time = 0.0;

  int dim() const { return settings.dim; }
  const Vec& region_lo() const { return lo_; }
  const Vec& region_hi() const { return hi_; }
  bool periodic(int axis) const { return periodic_[axis]; }
  Sources fluid_sources() const { return sources_of(fluid_cells, fluid.x); }
  Sources wall_sources() const { return sources_of(wall_cells, walls.x); }
  bool has_walls() const { return walls.size() > 0; }

  // Wraps periodic positions, sorts the fluid by cell and records the build positions.
  void sort_fluid();
  void sort_walls();
  // After a restart: the cell lists of the saved order and build positions (no re-sort).
  void restore_cells();
  // After positions changed: drops lost particles, re-sorts when the lists went stale.
  void after_drift();
  // A particle is lost once it leaves [keep_lo, keep_hi] (by default the particle region). Beyond
  // an open side that gravity pulls back toward the fluid the bound is infinite: a splash above
  // the open top of a tank is in flight and falls back (the cell grid clamps it into its last
  // row of cells, where the neighbour search stays exact); it is lost only if it comes down
  // outside the walls.
  // box_lo, box_hi: the scene's box, whose open sides are the tops of the walls beside them.
  void set_escape_bounds(const Vec& keep_lo, const Vec& keep_hi, const Vec& box_lo,
                         const Vec& box_hi);
  // Where particle i is: `inside` the escape bounds, beyond side 2 a (lower) or 2 a + 1 (upper)
  // of axis a, or `not_finite`.
  static constexpr int inside = -1, not_finite = 6;
  int escape(long i) const;
  // The time-step maxima of the current state (after a start or a restart).
  void measure_maxima();
  void equation_of_state();
  void hydrostatic_density();

 private:
  void after_drift(double moved2, long leaving);
  void drop_lost(const std::vector<char>& out, long count);
  // "3 beyond x = 4.04 m, 1 not finite": where the lost particles went.
  std::string lost_summary() const;
  bool over_a_wall(long i, int lost_axis) const;
  Vec lo_, hi_, keep_lo_, keep_hi_, box_lo_, box_hi_;
  long lost_logged_ = 0;  // the count at the last log line
  std::array<bool, 3> periodic_;
};

}  // namespace parallax::sph
