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
  source: Ghia, Ghia & Shin (1982), J. Comput. Phys. 48:387-411, Tables I and II; Botella & Peyret (1998), Computers & Fluids 27:421-433, the centre-line extrema of their Chebyshev solution
  ghia: Re1000
  values: {centreline_u_min: -0.3885698, centreline_v_max: 0.3769447, centreline_v_min: -0.5270772}
solvers:
  eulerian:
    levels: [{cells: [128, 128]}, {cells: [256, 256]}]
    quick_levels: 1
checks:
  - metric: ghia_max_deviation
    solver: eulerian
    levels: [1]
    below: 0.03
    about: largest deviation of the centre-line velocities from Ghia, Ghia & Shin (1982) at their table points, in lid speeds (Re 1000, 256^2; about 17 minutes on one core, a report item); Ghia's band - their 129^2 tables are themselves 0.006 to 0.012 off Botella & Peyret's extrema (u_min -0.38289, v_max 0.37095, v_min -0.51550), so a deviation of that size is theirs, not the solver's
  - metric: ghia_max_deviation
    solver: eulerian
    levels: [0]
    below: 0.03
    about: the same at 128^2, the level the CI test runs
  - metric: botella_max_deviation
    solver: eulerian
    levels: [0]
    below: 1.0e-2
    about: the largest deviation of the three centre-line extrema (u_min on x = 1/2, v_max and v_min on y = 1/2) from Botella & Peyret's Chebyshev solution, in lid speeds, at 128^2, the level the CI test runs (measured 7.6e-3, v_min)
  - metric: botella_max_deviation
    solver: eulerian
    levels: [1]
    below: 3.0e-3
    about: the same at 256^2 (measured 2.2e-3; the deviation from Ghia grows meanwhile, 0.0122 to 0.0166, because their 129^2 tables are off by that much)
  - metric: botella_max_deviation
    solver: eulerian
    levels: [0, 1]
    order: 1.6
    about: the extrema converge to the high-accuracy reference at second order in h (measured 1.80 from 128^2 to 256^2, each extremum 1.79 to 1.81); the 1.6 leaves room for the pre-asymptotic range of a second-order scheme; against Ghia the same runs give an order of -0.44
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
