name: cavity-re100
about: Lid-driven square cavity at Re = 100, run to steady state; centre-line velocities against Ghia, Ghia & Shin (1982)
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: wall
  right: wall
  bottom: wall
  top: {wall: {velocity: [1.0, 0.0]}}
time: {end: 30.0, cfl: 0.5}
output: {interval: 5.0}
monitor:
  interval: 0.05
  probes: {centre: [0.5, 0.5]}
reference:
  source: Ghia, Ghia & Shin (1982), J. Comput. Phys. 48:387-411, Tables I and II
  ghia: Re100
solvers:
  eulerian:
    levels: [{cells: [64, 64]}, {cells: [128, 128]}]
    quick_levels: 2
checks:
  - metric: ghia_max_deviation
    solver: eulerian
    levels: [1]
    below: 0.02
    about: largest deviation of the centre-line velocities from Ghia, Ghia & Shin (1982) at their table points, in lid speeds (Re 100, 128^2)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
sweeps:
  - name: dt-viscosity
    solver: eulerian
    vary: {time.dt: "0.002:0.032:9:log", fluid.viscosity: "1.0e-2:1.0e-5:4:log"}
    set: {time.end: 10, output.interval: 5}
    beyond_bounds: true
    about: "The fixed step against the Reynolds number U L / nu = 100 to 1e5 (64^2 cells, 10 s from rest): where AB2 convection with Crank–Nicolson viscosity breaks, beside the solver's bounds (the advective CFL 0.5 it aims at and the strict AB2/CN von Neumann limit, eulerian/von_neumann.h)"
