name: cylinder-dfg-2d1
about: Schäfer & Turek (1996) benchmark 2D-1, steady flow past a cylinder in a channel at Re = 20; drag, lift, pressure difference and recirculation length
fluid: {density: 1.0, viscosity: 1.0e-3}
domain:
  box: [[0.0, 0.0], [2.2, 0.41]]
  left: {inflow: {profile: parabolic, velocity: 0.3}}
  right: outflow
  bottom: wall
  top: wall
bodies: [{name: cylinder, circle: {center: [0.2, 0.2], radius: 0.05}}]
time: {end: 10.0, cfl: 0.5}
output: {interval: 4.0}
monitor: {interval: 0.01, forces: [cylinder]}
reference:
  source: Schäfer & Turek (1996), Notes Numer. Fluid Mech. 52:547-566; values of John & Matthies (2001), Int. J. Numer. Meth. Fluids 37:885
  velocity: 0.2
  length: 0.1
  values: {drag_coefficient: 5.57953523384, lift_coefficient: 0.010618948146, pressure_difference: 0.11752016697, recirculation_length: 0.0847}
solvers:
  sph:
    levels: [{spacing: 0.005}, {spacing: 0.0025}, {spacing: 0.00125}]
    quick_levels: 1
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
    quick_levels: 2
    # fluxes through the cut faces integrated over their open part (eulerian/cut_flux.h): drag,
    # pressure difference and the two force measurements' difference then converge from level
    # to level, where the staircase's drag error did not (0.055, 0.027, 0.039 %)
    cut_cells: true
checks:
  - metric: drag_coefficient
    solver: eulerian
    above: 5.57
    below: 5.59
    about: drag coefficient (momentum balance over a box one radius off the body) inside the 1996 band [5.57, 5.59] of Schäfer & Turek on every level (measured 5.58341, 5.58131 at D/16, D/32 and +0.012 % of 5.57953523384 at D/64)
  - metric: lift_coefficient
    solver: eulerian
    above: 0.0104
    below: 0.0110
    about: lift coefficient inside the band [0.0104, 0.0110] of Schäfer & Turek on every level (measured 0.010499, 0.010443 at D/16, D/32; -0.37 % of 0.010618948146 at D/64)
  - metric: pressure_difference
    solver: eulerian
    levels: [2]
    above: 0.1172
    below: 0.1176
    about: pressure difference p(0.15, 0.2) - p(0.25, 0.2) on the finest level inside the 1996 band [0.1172, 0.1176] (-0.10 % of 0.11752016697 at D/64); the coarser levels are outside it (0.115172 and 0.116962, -2.0 % and -0.47 %, converging at second order)
  - metric: recirculation_length
    solver: eulerian
    above: 0.0842
    below: 0.0852
    about: recirculation length behind the cylinder inside the band [0.0842, 0.0852]
  - metric: force_balance_difference
    solver: eulerian
    kind: health
    levels: [2]
    below: 0.01
    about: surface-integral and momentum-balance drag agree within 1% on the finest level
  - metric: force_balance_difference
    solver: eulerian
    kind: health
    levels: [0, 1, 2]
    order: 0.8
    about: the surface integral converges to the momentum balance as the grid is refined
  - metric: drag_coefficient_change
    solver: eulerian
    kind: health
    below: 1.0e-6
    about: the run reaches the steady state - the drag's relative change over the last tenth of the run below 1e-6, far under the 1996 drag band's half-width (0.18 %), so the measured drag is the steady one (measured 1.2e-7 at D/32)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
  # SPH (sph/README.md, "Bodies and open boundaries"): D/20 runs in CI, D/40 and D/80 in the full
  # report (about 15 min and 2 h on 2 threads)
  - metric: drag_coefficient
    solver: sph
    levels: [0]
    above: 5.41215
    below: 5.74692
    about: drag coefficient (momentum exchange on the body's particles, the mean over the last quarter of the run) within 3 % of 5.57953523384 at D/20 and D/40 (measured +2.1 % at D/20, +2.4 % at D/40 - not converging, sph/README.md)
  - metric: drag_coefficient
    solver: sph
    levels: [1]
    above: 5.41215
    below: 5.74692
    about: drag coefficient (momentum exchange on the body's particles, the mean over the last quarter of the run) within 3 % of 5.57953523384 at D/20 and D/40 (measured +2.1 % at D/20, +2.4 % at D/40 - not converging, sph/README.md)
  - metric: drag_coefficient
    solver: sph
    levels: [2]
    above: 5.52374
    below: 5.63533
    about: drag coefficient within 1 % at D/80
    open: "the 1 % aim of issue 21 at D/80: not yet run (about 2 h on 2 threads)"
  - metric: pressure_difference
    solver: sph
    levels: [0]
    above: 0.11399
    below: 0.12105
    about: pressure difference between the front and back points within 3 % of 0.11752016697 at D/20 and D/40 (measured +0.004 % at D/20, -2.1 % at D/40)
  - metric: pressure_difference
    solver: sph
    levels: [1]
    above: 0.11399
    below: 0.12105
    about: pressure difference between the front and back points within 3 % of 0.11752016697 at D/20 and D/40 (measured +0.004 % at D/20, -2.1 % at D/40)
  - metric: recirculation_length
    solver: sph
    levels: [1]
    above: 0.080465
    below: 0.088935
    about: recirculation length (the mean centre-line profile over the last quarter) within 5 % of 0.0847 at D/40
    open: "issue 21: measured 0.0628 at D/20 (-26 %) and 0.0641 at D/40 (-24 %): the wake is short and weak, and does not converge to the reference with the spacing (sph/README.md)"
  - metric: force_balance_difference
    solver: sph
    kind: health
    levels: [0]
    below: 0.03
    about: momentum exchange and the surface integral of the interpolated stress agree within 3 % (measured 0.9 % at D/20)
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
    above: 0.99
    below: 1.01
    about: the particles' volumes m / rho tile the channel around the body within 1 % (measured 0.996 at D/20)
  - metric: drag_coefficient_change
    solver: sph
    kind: health
    below: 0.02
    about: the drag's mean settles - it moves by less than 2 % between the last two eighths of the run, twice the standard error of an eighth's mean under the acoustic noise (the drag's standard deviation is 5.4 % of its mean at D/20, correlated over about 0.05 s - some 25 independent samples in an eighth); measured 0.9 % at D/20, 0.7 % at D/40
  - metric: drag_coefficient
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [0]
    below: 0.03
    about: SPH's drag within 3 % of the Eulerian solver's at D/32 (measured 2.1 % at D/20, 2.4 % at D/40)
  - metric: drag_coefficient
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [1]
    below: 0.03
    about: SPH's drag within 3 % of the Eulerian solver's at D/32 (measured 2.1 % at D/20, 2.4 % at D/40)
  - metric: pressure_difference
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [0]
    below: 0.03
    about: SPH's pressure difference within 3 % of the Eulerian solver's at D/32 (measured 0.5 % at D/20, 1.6 % at D/40)
  - metric: pressure_difference
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [1]
    below: 0.03
    about: SPH's pressure difference within 3 % of the Eulerian solver's at D/32 (measured 0.5 % at D/20, 1.6 % at D/40)
  - metric: wake_velocity_difference_l2
    solver: sph
    kind: cross
    against: eulerian
    against_level: 1
    levels: [1]
    below: 0.03
    about: the velocity on the centre line from the rear point 2 D downstream within 3 % of the inflow's mean speed of the Eulerian solver's at D/32 (RMS, the last output)
    open: "issue 21: measured 0.083 at D/20 and 0.070 at D/40: SPH's recirculation is short and weak (sph/README.md)"
