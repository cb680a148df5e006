name: cylinder-dfg-2d3
about: Schäfer & Turek (1996) benchmark 2D-3, flow past a cylinder with the inflow rising and falling as sin(pi t / 8) over t in [0, 8] (Re from 0 to 100 and back); maximum drag and lift
fluid: {density: 1.0, viscosity: 1.0e-3}
domain:
  box: [[0.0, 0.0], [2.2, 0.41]]
  left: {inflow: {profile: parabolic, velocity: 1.5, sine_half_period: 8.0}}
  right: outflow
  bottom: wall
  top: wall
bodies: [{name: cylinder, circle: {center: [0.2, 0.2], radius: 0.05}}]
time: {end: 8.0, cfl: 0.5}
output: {interval: 1.0}
monitor: {forces: [cylinder]}
reference:
  source: John (2004), Int. J. Numer. Meth. Fluids 44:777-788 (drag maximum at t = 3.93625, lift maximum at t = 5.693125)
  velocity: 1.0
  length: 0.1
  values: {drag_coefficient_max: 2.950921575, lift_coefficient_max: 0.47795, pressure_difference: -0.1116}
solvers:
  sph:
    # Not in the quick report (CI): at D/20 it costs 250 s, over CI's budget; D/10 is too coarse
    # (11 particles lost, force spikes of 11 and 17 as the inflow stops). Full report only.
    levels: [{spacing: 0.005}, {spacing: 0.0025}, {spacing: 0.00125}]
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
    above: 2.92141235925
    below: 2.98043079075
    about: maximum drag coefficient over t in [0, 8] within 1% of 2.950921575 (John 2004)
  - metric: lift_coefficient_max
    solver: eulerian
    levels: [1]
    above: 0.4636115
    below: 0.4922885
    about: maximum lift coefficient within 3% of 0.47795 (John 2004)
  - metric: pressure_difference
    solver: eulerian
    levels: [1]
    above: -0.113832
    below: -0.109368
    about: pressure difference p(0.15, 0.2) - p(0.25, 0.2) at t = 8 within 2% of -0.1116 (John 2004)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
  # SPH (sph/README.md, "Bodies and open boundaries"): the full report only (D/20 health, the
  # targets of issue 21 at D/40)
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
  - metric: drag_coefficient_max
    solver: sph
    levels: [1]
    above: 2.86239393
    below: 3.03944922
    about: maximum drag coefficient within 3 % of 2.950921575 (John 2004) at D/40
    open: "issue 21: not yet run at D/40"
  - metric: lift_coefficient_max
    solver: sph
    levels: [1]
    above: 0.430155
    below: 0.525745
    about: maximum lift coefficient within 10 % of 0.47795 (John 2004) at D/40
    open: "issue 21: not yet run at D/40"
