name: gerstner-window
about: The Eulerian interior of Gerstner's wave (kA = 0.3) below the troughs, one wavelength periodic, down to one wavelength depth; the exact velocity imposed on top and bottom
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, -1.0], [1.0, -0.1]]
  left: periodic
  right: periodic
  bottom: exact
  top: exact
initial:
  gerstner: {steepness: 0.3}
time: {periods: 2}
output: {interval: 0.4}
monitor:
  interval: 0.008
  probes: {upper: [0.5, -0.2]}
reference:
  source: analytic (Gerstner 1802); Eulerian mean current below the troughs -w k A^2 e^{2ky} (Weber 2025)
solvers:
  exact:
    levels: [{cells: [32, 32]}]
  eulerian:
    levels: [{cells: [16, 16]}, {cells: [32, 32]}, {cells: [64, 64]}]
    quick_levels: 3
checks:
  - metric: velocity_error_l2_native
    solver: eulerian
    order: 1.9
    about: the interior velocity error against the exact Eulerian field after two periods decreases at second order (16^2, 32^2, 64^2; dt by CFL, so dt ~ h)
  - metric: mean_current_error
    solver: eulerian
    below: 3.0e-3
    about: the Eulerian mean current below the troughs, averaged over x on each row, reproduces the exact one (about -w k A^2 e^{2ky}) to 0.3 % of its largest value (measured 1.1e-3 at 16^2, the worst level; the bound was 1 %)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
