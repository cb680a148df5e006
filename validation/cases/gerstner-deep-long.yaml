name: gerstner-deep-long
about: Gerstner's deep-water wave at kA = 0.3 (as gerstner-deep) over a hundred periods, for the label solver's long-run energy and phase (scheme spectral)
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, -1.0], [1.0, 0.0]]
  left: periodic
  right: periodic
  bottom: exact
  top: free_surface
initial:
  gerstner: {steepness: 0.3}
time: {periods: 100}
output: {interval: 8.0}
monitor:
  interval: 0.04
  gauges: {middle: 0.5}
reference:
  source: analytic (Gerstner 1802); X = a - A e^{kb} sin(ka - wt), Y = b + A e^{kb} cos(ka - wt), w^2 = g k
solvers:
  lagrangian:
    scheme: spectral
    levels: [{cells: [17, 16], dt: 0.002, cfl: 1.0}]
    quick_levels: 0
checks:
  - metric: energy_drift
    solver: lagrangian
    below: 1.0e-6
    about: issue 5 - the step energy within 1e-6 of the first step's, relative to E_kin(0), over 100 periods (measured 1.1e-7 at kA = 0.3 and 8.8e-9 at kA = 0.1; the bottom line's work, 3.0e-5 and 2.8e-5, is in the balance, as the bottom moves on the exact orbits while the computed wave lags them by its phase error)
  - metric: phase_speed_error_native
    solver: lagrangian
    below: 1.0e-4
    about: the phase speed over 100 periods (measured 9.9e-6)
  - metric: jacobian_constraint_residual_max
    solver: lagrangian
    kind: residual
    below: 1.0e-11
    about: J at the Newton tolerance over 40 000 steps
  - metric: cauchy_invariant_drift_max
    solver: lagrangian
    kind: residual
    below: 1.0e-10
    about: the Cauchy invariant at its initial value over 40 000 steps
