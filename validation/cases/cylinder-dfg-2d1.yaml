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
