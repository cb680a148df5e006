name: gerstner-deep-compare
about: Gerstner's deep-water wave at kA = 0.3 (as gerstner-deep) over two periods, for the label solver's and the SPH solver's error against cost on the same wave (parallax bench)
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
time: {periods: 2}
output: {interval: 0.4}
monitor:
  interval: 0.008
  gauges: {middle: 0.5}
reference:
  source: analytic (Gerstner 1802); X = a - A e^{kb} sin(ka - wt), Y = b + A e^{kb} cos(ka - wt), w^2 = g k
solvers:
  exact:
    levels: [{cells: [32, 32]}]  # the closed form on a 32 x 32 label grid: the reference line
    quick_levels: 0
  lagrangian:
    # The vorticity scheme (as gerstner-deep), dt = T/800; --set solvers.lagrangian.scheme=q2 with
    # cells [8, 8], [16, 16], [32, 32] gives the Q2 scheme's figures (lagrangian/README.md).
    scheme: spectral
    levels: [{cells: [9, 8], dt: 0.001, cfl: 1.0}, {cells: [13, 12], dt: 0.001, cfl: 1.0}, {cells: [17, 16], dt: 0.001, cfl: 1.0}]
    quick_levels: 0  # a benchmark (parallax bench), not CI-sized
  sph:
    # The wave settings of gerstner-deep (no artificial viscosity, no shifting, h = 2 dx).
    levels: [{spacing: 0.05}, {spacing: 0.025}, {spacing: 0.0125}]
    quick_levels: 0
    h_over_dx: 2.0
    artificial_viscosity: 0.0
    regularity: none
