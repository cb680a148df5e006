name: poiseuille-2d
about: Plane Poiseuille flow started from rest between walls 1 mm apart, driven by a body force (Morris, Fox & Zhu 1997), Re = 0.025
fluid: {density: 1000.0, viscosity: 1.0e-6}
body_force: [2.0e-4, 0.0]
domain:
  box: [[0.0, 0.0], [1.0e-3, 1.0e-3]]
  left: periodic
  right: periodic
  bottom: wall
  top: wall
initial: poiseuille
time: {end: 1.0}
output: {interval: 0.1}
monitor:
  interval: 0.005
  probes: {centre: [0.5e-3, 0.5e-3]}
reference:
  source: analytic; u(y, t) = a y (H - y) / (2 nu) minus its odd-sine start-up series
solvers:
  exact:
    levels: [{cells: [20, 20]}]
  eulerian:
    levels: [{cells: [8, 10], dt: 0.02}, {cells: [8, 20], dt: 0.01}, {cells: [8, 40], dt: 0.005}]
    quick_levels: 3
  sph:
    # h = 1.5 dx: on the lattice the kernel's first moment sum V_b x_ab dW/dx is 0.997 (0.974 at the
    # default 1.3, which would make the viscous operator 2.6 % weak).
    levels: [{cells: [20, 20]}, {cells: [40, 40]}]
    h_over_dx: 1.5
checks:
  - metric: velocity_error_l2
    solver: eulerian
    order: 1.9
    about: second order against the start-up series at t = 1 (10, 20, 40 cells across, dt ~ h)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
  - metric: velocity_error_l2
    solver: sph
    below: 0.02
    about: issue 6 - the profile at t = 1 (steady to 5e-5) within 2 % of the start-up solution, relative L2 on 64^2 points
  - metric: velocity_difference_l2
    solver: sph
    against: eulerian
    below: 4.0e-3
    about: "SPH (20^2) against the Eulerian solver's finest run (8 x 40), largest RMS difference over the output times in units of the peak speed a H^2 / 8 nu; guards the measured 1.9e-3 (about half the bound)"
  - metric: velocity_difference_l2
    solver: sph
    against: exact
    below: 4.0e-3
    about: "SPH (20^2) against the start-up series on the sample grid; guards the measured 1.9e-3 (about half the bound); velocity_error_l2 holds SPH to issue 6's 2 % at t = 1"
  - metric: velocity_difference_l2
    solver: eulerian
    levels: [2]
    against: exact
    below: 3.0e-4
    about: "the Eulerian solver's finest run (8 x 40) against the start-up series on the sample grid; guards the measured 1.6e-4 (about half the bound); its order in h is judged by velocity_error_l2"
