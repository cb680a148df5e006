name: gerstner-deep-period-ka01
about: Gerstner's deep-water wave at kA = 0.1 over one period, for the label solver's convergence in label spacing (second order), the constraint and the energy
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, -1.0], [1.0, 0.0]]
  left: periodic
  right: periodic
  bottom: exact
  top: free_surface
initial:
  gerstner: {steepness: 0.1}
time: {periods: 1}
output: {interval: 0.4}
monitor:
  interval: 0.008
  gauges: {middle: 0.5}
reference:
  source: analytic (Gerstner 1802); X = a - A e^{kb} sin(ka - wt), Y = b + A e^{kb} cos(ka - wt), w^2 = g k
solvers:
  exact:
    levels: [{cells: [32, 32]}]
  lagrangian:
    # dt = T/800 everywhere: the time error (second order, self-convergence ratio 3.9 at 16^2) is far
    # below the space error, so the levels measure the order in label spacing.
    levels: [{cells: [8, 8], dt: 0.001, cfl: 1.0}, {cells: [16, 16], dt: 0.001, cfl: 1.0}, {cells: [32, 32], dt: 0.001, cfl: 1.0}]
    quick_levels: 3
checks:
  - metric: position_error_max
    solver: lagrangian
    order: 1.8
    about: issue 5 - max over labels of |X - X_exact| / A after one period at second order in label spacing (measured 0.103, 0.028, 0.0073)
  - metric: phase_speed_error_native
    solver: lagrangian
    levels: [1, 2]
    below: 1.0e-4
    about: issue 5 - the phase of the surface line's first Fourier mode in a, least-squares fit over the period, against c = omega / k (measured 6.4e-5 at 16^2, 2.4e-5 at 32^2)
  - metric: jacobian_error_max
    solver: lagrangian
    kind: residual
    below: 1.0e-11
    about: issue 5 - J = J0 at solver tolerance every step
  - metric: energy_drift
    solver: lagrangian
    below: 1.0e-6
    about: max |E(t) - E(0)| / E_kin(0) over the period (measured 3.6e-7, 2.3e-8, 1.5e-9)
