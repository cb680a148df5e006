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
  sph:
    levels: [{spacing: 0.005}, {spacing: 0.0025}, {spacing: 0.00125}]
    # Not in the quick report (CI) since issue 25: at D/20 its 8 s cost 320-370 s, the largest
    # entry of CI, for health checks that 2D-1 at D/20 runs there too; full report only, as 2D-3.
    quick_levels: 0
    # Against clumping where the wake's pressure is negative: the difference form of the pressure
    # term there (Sun et al. 2018's tensile instability control), not shifting (which moves
    # particles across the shear layers with their velocity) nor a background pressure (whose
    # discrete sum over disordered neighbours pushes particles): 2D-1 at D/20, drag 5.70 with
    # it, 6.06 with shifting and a background of 2 rho0 U^2, 5.87 with the background alone;
    # without any, a void opens behind the body at t = 3.4 s (sph/README.md)
    regularity: none
    pressure_gradient: tensile_control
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
  # SPH (sph/README.md, "Bodies and open boundaries"): D/20, where the wake sheds weakly, and the
  # targets of issue 21 at D/40 (about 1 h on 2 threads) and D/80, all in the full report
  - metric: particle_count_imbalance
    solver: sph
    kind: health
    below: 0.5
    about: particles at t = 0 + in - out - backflow - lost = the fluid's count, exactly (the buffers' bookkeeping)
  - metric: particles_lost
    solver: sph
    kind: health
    below: 0.5
    about: no fluid particle leaves the channel but through the outflow buffer
  - metric: fluid_volume_ratio
    solver: sph
    kind: health
    above: 0.98
    below: 1.02
    about: the particles' volumes m / rho tile the channel around the body within 2 % (measured 0.993 on 2D-2 at D/20)
  - metric: strouhal_number
    solver: sph
    levels: [1]
    above: 0.29731
    below: 0.30637
    about: Strouhal number within 1.5 % of 0.30184 at D/40
    open: "issue 21: not yet run at D/40; at D/20 the wake sheds weakly (lift amplitude about 0.3 against 1.0)"
  - metric: drag_coefficient_max
    solver: sph
    levels: [1]
    above: 3.13057
    below: 3.32421
    about: maximum drag coefficient (of its periodic part) within 3 % of 3.22739 at D/40
    open: "issue 21: not yet run at D/40"
  - metric: lift_coefficient_max
    solver: sph
    levels: [1]
    above: 0.93725
    below: 1.03591
    about: maximum lift coefficient (of its periodic part) within 5 % of 0.98658 at D/40
    open: "issue 21: not yet run at D/40"
  - metric: strouhal_number
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [1]
    below: 0.015
    about: SPH's Strouhal number within 1.5 % of the Eulerian solver's at D/32
    open: "issue 21: not yet run at D/40"
  - metric: drag_coefficient_max
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [1]
    below: 0.03
    about: SPH's maximum drag within 3 % of the Eulerian solver's at D/32
    open: "issue 21: not yet run at D/40"
