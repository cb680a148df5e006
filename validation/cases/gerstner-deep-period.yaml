name: gerstner-deep-period
about: Gerstner's deep-water wave at kA = 0.3 (as gerstner-deep) over one period, for the label solver's convergence in label spacing (second order), the constraint and the energy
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
    about: issue 5 - max over labels of |X - X_exact| / A after one period converges at second order in label spacing (measured 0.080, 0.022, 0.0055 on 8^2, 16^2, 32^2)
  - metric: velocity_error_l2_native
    solver: lagrangian
    order: 1.8
    about: the mass-weighted L2 velocity error of the labels at second order (measured 0.050, 0.012, 0.0029)
  - metric: pressure_error_l2_native
    solver: lagrangian
    order: 1.8
    about: the pressure (multiplier plus rho g . X) against Gerstner's p(b) at second order (measured 8.4e-4, 2.0e-4, 5.0e-5)
  - metric: jacobian_error_max
    solver: lagrangian
    kind: residual
    below: 1.0e-11
    about: issue 5 - J = J0 at solver tolerance every step (SHAKE tolerance 1e-12 on the weighted mean of J - J0 per vertex)
  - metric: energy_drift
    solver: lagrangian
    levels: [1, 2]
    below: 1.0e-6
    about: max |E(t) - E(0)| / E_kin(0) over the period (RATTLE is symplectic; measured 1.6e-7, 1.2e-8); over 100 periods see the README (the grid tangles first at this steepness)
