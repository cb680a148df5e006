name: gerstner-deep-labels
about: Gerstner's deep-water wave at kA = 0.3 (as gerstner-deep) over ten periods, for the label solver's convergence in label spacing (scheme spectral)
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
time: {periods: 10}
output: {interval: 0.4}
monitor:
  interval: 0.008
  gauges: {middle: 0.5}
reference:
  source: analytic (Gerstner 1802); X = a - A e^{kb} sin(ka - wt), Y = b + A e^{kb} cos(ka - wt), w^2 = g k
solvers:
  lagrangian:
    # Fourier x Chebyshev labels: the error falls faster than any power of the spacing, so one node
    # more per axis is a level. dt = T/3200 keeps the time error (1.0e-5 A after ten periods, the
    # error of 13 x 12 labels) under these levels' space error; 7 x 6 labels do not resolve the
    # wave (grid-scale growth stops the run at 0.5 s).
    scheme: spectral
    levels: [{cells: [9, 8], dt: 0.00025, cfl: 1.0}, {cells: [10, 9], dt: 0.00025, cfl: 1.0}, {cells: [11, 10], dt: 0.00025, cfl: 1.0}]
    quick_levels: 0
checks:
  - metric: position_error_max
    solver: lagrangian
    order: 1.8
    about: issue 5 - the position error after ten periods converges at least at second order in label spacing (spectrally; measured 8.2e-4, 1.23e-4, 1.66e-5 on 9 x 8, 10 x 9, 11 x 10 labels)
  - metric: velocity_error_l2_native
    solver: lagrangian
    order: 1.8
    about: the mass-weighted L2 velocity error likewise (measured 1.24e-4, 2.2e-5, 1.06e-5)
