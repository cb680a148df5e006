name: taylor-green-2d-time
about: The decaying Taylor–Green vortex at Re = U L / nu = 0.25 on a fixed fine grid with fixed steps, for the order in time (the viscous decay sets the time scale, so the Crank–Nicolson error dominates the spatial one)
fluid: {density: 1.0, viscosity: 4.0}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
initial:
  taylor_green: {velocity: 1.0}
time: {end: 0.01, cfl: 0.6}
monitor:
  interval: 0.001
reference:
  source: analytic (Taylor & Green 1937); u = -U cos kx sin ky exp(-2 nu k^2 t), 2 nu k^2 = 316 /s
solvers:
  exact:
    levels: [{cells: [32, 32]}]
  eulerian:
    levels: [{cells: [256, 256], dt: 1.0e-3}, {cells: [256, 256], dt: 5.0e-4}, {cells: [256, 256], dt: 2.5e-4}]
    quick_levels: 3
checks:
  - metric: velocity_error_l2
    solver: eulerian
    order: 1.9
    about: second order in time at a fixed 256^2 grid (fixed dt 1e-3, 5e-4, 2.5e-4; 2 nu k^2 dt from 0.32 to 0.08)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
