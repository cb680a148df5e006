name: gerstner-deep-long-steep
about: Gerstner's deep-water wave at kA = 0.6 over a hundred periods (scheme spectral), where the wave is linearly unstable (0.16 1/s, lagrangian/README.md); the run stays near the exact wave, and keeps its energy, while the perturbation that the time step seeds is still small
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, -1.0], [1.0, 0.0]]
  left: periodic
  right: periodic
  bottom: exact
  top: free_surface
initial:
  gerstner: {steepness: 0.6}
time: {periods: 100}
output: {interval: 8.0}
monitor:
  interval: 0.04
  gauges: {middle: 0.5}
reference:
  source: analytic (Gerstner 1802); X = a - A e^{kb} sin(ka - wt), Y = b + A e^{kb} cos(ka - wt), w^2 = g k
solvers:
  lagrangian:
    # The instability grows from the scheme's O(dt^2) error by e^13 over the hundred periods: at
    # dt = 0.002 the run stops unstable at 67 s (the grid-scale bound), at dt = 1.25e-4 it ends at
    # 1.2 % of A from the exact wave with the energy balance at 1.4e-6, at dt = 6.25e-5 (1.28 M
    # steps, 5.5 to 8 min on one core) at 0.27 % and 8.3e-7.
    scheme: spectral
    levels: [{cells: [17, 16], dt: 0.0000625, cfl: 1.0}]
    quick_levels: 0
checks:
  - metric: energy_drift
    solver: lagrangian
    below: 1.0e-6
    about: issue 5 - the energy balance over 100 periods at kA = 0.6, relative to E_kin(0) (measured 8.3e-7; 1.4e-6 at dt = 1.25e-4, as the unstable mode grows from a four times larger seed)
  - metric: phase_speed_error_native
    solver: lagrangian
    below: 1.0e-4
    about: the phase speed over 100 periods (measured 1.3e-7)
  - metric: cauchy_invariant_drift_max
    solver: lagrangian
    kind: residual
    below: 1.0e-10
    about: the Cauchy invariant at its initial value over 1.28 million steps (measured 9.4e-12)
