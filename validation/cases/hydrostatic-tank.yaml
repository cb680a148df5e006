name: hydrostatic-tank
about: Water at rest in a 1 m wide tank filled to 1 m; rest must stay rest and the pressure stay rho g (H - y)
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, 0.0], [1.0, 1.2]]
  left: wall
  right: wall
  bottom: wall
  top: free_surface
initial:
  hydrostatic: {depth: 1.0}
time: {end: 20.0}
output: {interval: 1.0}
monitor:
  interval: 0.02
  probes: {middle: [0.5, 0.5]}
reference:
  source: analytic; u = 0, p = rho g (H - y)
solvers:
  exact:
    levels: [{cells: [20, 24]}]
  sph:
    # At rest no regularisation is needed; shifting keeps the free-surface rows jittering (median
    # max |u| over 10-20 s: 3.2e-3 m/s with it, 1.8e-3 without).
    levels: [{spacing: 0.025}]
    regularity: none
checks:
  - metric: max_velocity
    solver: sph
    below: 3.132e-3
    about: issue 6 - after 20 s the particles stay at rest, max |u| < 1e-3 sqrt(g H) (H = 1 m)
  - metric: pressure_profile_error
    solver: sph
    below: 0.02
    about: issue 6 - p within 2 % of rho g (H - y) (relative L2 over the particles more than one kernel support below the surface)
  - metric: velocity_difference_l2
    solver: sph
    against: exact
    below: 1.5e-2
    about: "rest against rest, in units of sqrt(g H): the largest RMS difference is SPH's start-up transient (7.0e-3 at t = 1 s, 3e-5 by t = 20 s, where max_velocity judges it); the bound is about twice the measured"
