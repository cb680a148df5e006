name: cylinder-dfg-2d2
about: Schäfer & Turek (1996) benchmark 2D-2, periodic vortex shedding behind a cylinder in a channel at Re = 100; maximum drag and lift and the Strouhal number once shedding is established
fluid: {density: 1.0, viscosity: 1.0e-3}
domain:
  box: [[0.0, 0.0], [2.2, 0.41]]
  left: {inflow: {profile: parabolic, velocity: 1.5}}
  right: outflow
  bottom: wall
  top: wall
bodies: [{name: cylinder, circle: {center: [0.2, 0.2], radius: 0.05}}]
time: {end: 8.0, cfl: 0.5}
output: {interval: 2.0}
monitor: {forces: [cylinder], statistics_from: 5.0}
reference:
  source: Schäfer & Turek (1996), Notes Numer. Fluid Mech. 52:547-566 (the bands accepted there); values of FEATFLOW's 2014 reference computation (Q2/P1 finite elements, level 6, dt = 1/1600; level 5 agrees to 0.04 %), validation/reference/cylinder_dfg_benchmark.csv
  velocity: 1.0
  length: 0.1
  values: {drag_coefficient_max: 3.22739, drag_coefficient_min: 3.16426, lift_coefficient_max: 0.98658, lift_coefficient_min: -1.02129, strouhal_number: 0.30184}
solvers:
  eulerian:
    levels: [{spacing: 0.00625}, {spacing: 0.003125}, {spacing: 0.0015625}]
    quick_levels: 1
checks:
  - metric: drag_coefficient_max
    solver: eulerian
    levels: [1]
    above: 3.22
    below: 3.24
    about: maximum drag coefficient over the established shedding inside the band [3.22, 3.24] (D/32)
  - metric: lift_coefficient_max
    solver: eulerian
    levels: [1]
    above: 0.99
    below: 1.01
    about: maximum lift coefficient inside the band [0.99, 1.01] (D/32)
    open: "issue 7: the 1996 band lies above the high-precision value 0.98658 (FEATFLOW level 6; level 5: 0.98620); measured 0.957, 0.972, 0.980 at D/16, D/32, D/64, converging to it (cut cells 0.977, 0.981, 0.983 at D/32, D/48, D/64)"
  - metric: lift_coefficient_max
    solver: eulerian
    levels: [1]
    above: 0.96685
    below: 1.00631
    about: maximum lift coefficient at D/32 (the level CI runs) within 2 % of FEATFLOW's 0.98658; the error converges at first order to it (-3.00, -1.49, -0.72 % at D/16, D/32, D/64), so D/32 meets 2 % (measured -1.49 %) and the 1 % of the finest level below is the full report's
  - metric: lift_coefficient_min
    solver: eulerian
    levels: [1]
    above: -1.04172
    below: -1.00086
    about: minimum lift coefficient at D/32 within 2 % of FEATFLOW's -1.02129 (measured -1.00788, -1.31 %; -2.51, -1.31, -0.68 % at D/16, D/32, D/64)
  - metric: lift_coefficient_max
    solver: eulerian
    levels: [2]
    above: 0.97671
    below: 0.99645
    about: maximum lift coefficient on the finest level within 1% (the half-width of the 1996 band) of FEATFLOW's 0.98658
  - metric: lift_coefficient_min
    solver: eulerian
    levels: [2]
    above: -1.03150
    below: -1.01108
    about: minimum lift coefficient on the finest level within 1% of FEATFLOW's -1.02129
  - metric: strouhal_number
    solver: eulerian
    above: 0.295
    below: 0.305
    about: Strouhal number f D / U of the lift inside the band [0.295, 0.305]
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
