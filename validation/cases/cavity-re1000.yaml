name: cavity-re1000
about: Lid-driven square cavity at Re = 1000, run to steady state; centre-line velocities against Ghia, Ghia & Shin (1982)
fluid: {density: 1.0, viscosity: 0.001}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: wall
  right: wall
  bottom: wall
  top: {wall: {velocity: [1.0, 0.0]}}
time: {end: 60.0, cfl: 0.5}
output: {interval: 10.0}
monitor:
  interval: 0.1
  probes: {centre: [0.5, 0.5]}
reference:
  source: Ghia, Ghia & Shin (1982), J. Comput. Phys. 48:387-411, Tables I and II
  ghia: Re1000
solvers:
  eulerian:
    levels: [{cells: [128, 128]}, {cells: [256, 256]}]
    quick_levels: 1
checks:
  - metric: ghia_max_deviation
    solver: eulerian
    levels: [1]
    below: 0.03
    about: largest deviation of the centre-line velocities from Ghia, Ghia & Shin (1982) at their table points, in lid speeds (Re 1000, 256^2; about 17 minutes on one core, a report item)
  - metric: ghia_max_deviation
    solver: eulerian
    levels: [0]
    below: 0.03
    about: the same at 128^2, the level the CI test runs
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
