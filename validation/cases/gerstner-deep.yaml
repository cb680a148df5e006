name: gerstner-deep
about: Gerstner's trochoidal deep-water wave, kA = 0.3, one wavelength (1 m) periodic, depth one wavelength, the bottom label line moving with the exact orbits, over ten periods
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
  exact:
    levels: [{cells: [32, 32]}]
  lagrangian:
    # The vorticity scheme (lagrangian/README.md): Fourier x Chebyshev labels, 17 nodes in a and 16
    # intervals in b, holding J and the Cauchy invariant of every cell. The levels halve dt on that
    # grid, whose space error (below 1e-6 A over a period, gerstner-deep-labels) is far below the
    # time error: they measure the order in time. The Q2 scheme tangles here after ~5 s (README).
    scheme: spectral
    levels: [{cells: [17, 16], dt: 0.002, cfl: 1.0}, {cells: [17, 16], dt: 0.001, cfl: 1.0}, {cells: [17, 16], dt: 0.0005, cfl: 1.0}]
    quick_levels: 1
  sph:
    # Wave settings (sph/README.md, wave decay): inviscid without artificial viscosity, no shifting
    # (both damp the wave), h = 2 dx. Defaults (alpha 0.02, shifting, h = 1.3 dx) decay at 0.34 1/s.
    levels: [{spacing: 0.025}, {spacing: 0.016666666666666666}]
    h_over_dx: 2.0
    artificial_viscosity: 0.0
    regularity: none
checks:
  - metric: phase_speed_error
    solver: sph
    below: 0.02
    about: the gauge's period within 2 % of 2 pi / sqrt(g k) over ten periods (measured 0.7 % at dx = 1/40)
  - metric: wave_amplitude_ratio
    solver: sph
    above: 0.5
    about: SPH waves attenuate; after ten periods the wave keeps at least half its amplitude (measured 0.74 at dx = 1/40, 0.08 with the default alpha, shifting and h)
  - metric: position_error_max
    solver: lagrangian
    order: 1.8
    about: issue 5 - max over labels of |X - X_exact| / A after ten periods, second order in dt (measured 6.6e-4, 1.7e-4, 4.2e-5 for dt = 0.002, 0.001, 0.0005)
  - metric: phase_speed_error_native
    solver: lagrangian
    below: 1.0e-4
    about: issue 5 - the surface's first Fourier mode travels at sqrt(g/k) within 1e-4 (measured 1.0e-5 at the default level, dt = 0.002)
  - metric: jacobian_constraint_residual_max
    solver: lagrangian
    kind: residual
    below: 1.0e-11
    about: issue 5 - J = J0 at the Newton tolerance (1e-12) in every cell at every step
  - metric: cauchy_invariant_drift_max
    solver: lagrangian
    kind: residual
    below: 5.0e-10
    about: issue 5 - the Cauchy invariant J w of every cell at its value at t = 0 to round-off, over the invariant's scale 2 omega (kA)^2 (measured 6.9e-12 and 1.5e-11 at dt = 0.002, 0.001 with kA = 0.3, 1.3e-10 at dt = 0.001 with kA = 0.1, the ten-period test at one tenth; the floor is the round-off of the velocity differences over dt through the spectral derivatives, which falls as kA while the invariant falls as (kA)^2, and grows as 1/dt; the bound, 1e-9 before, leaves a factor 2 over the 2.6e-10 that kA = 0.1 at dt = 0.0005 gives by that growth)
  - metric: energy_drift
    solver: lagrangian
    levels: [1]
    below: 1.0e-6
    about: issue 5 - the energy balance over ten periods, relative to E_kin(0) - the energy of each step at its midpoint against the first step's plus the work of the prescribed bottom line (measured at dt = 0.002, 0.001, 0.0005 - kA = 0.3 7.6e-9, 2.1e-9, 1.9e-9; kA = 0.6 6.4e-7 at dt = 0.002 and 1.6e-7 at dt = 0.001, the level checked)
  - metric: velocity_difference_l2
    solver: sph
    against: lagrangian
    below: 0.27
    about: "implied by SPH's own reference bounds on this wave: after ten periods amplitude ratio 0.5 and a 2 % period error (1.26 rad of phase) make a surface velocity difference |1 - 0.5 e^{1.26 i}| omega A = 0.97 omega A, times 0.28, the RMS over the box of the e^{kb} decay (k = 2 pi, depth 1): 0.27 omega A. Measured 0.149 (ratio 0.74, 0.7 % period error predict 0.13)"
  - metric: velocity_difference_l2
    solver: sph
    against: exact
    below: 0.27
    about: "as against the label solver: SPH's reference bounds (amplitude ratio 0.5, period 2 %) imply 0.27 omega A RMS over the box after ten periods; measured 0.148"
  - metric: velocity_difference_l2
    solver: lagrangian
    against: exact
    below: 4.0e-4
    about: "the label solver's position error after ten periods (6.6e-4 A at dt = 0.002, position_error_max) carried to the velocity, 6.6e-4 omega A at the surface times the RMS weight 0.28 of e^{kb} over the box, is 1.9e-4; measured 1.7e-4, the bound about twice that"
sweeps:
  - name: spectral-dt-steepness
    solver: lagrangian
    vary: {solvers.lagrangian.levels.0.dt: "0.005:0.16:6:log", initial.gerstner.steepness: "0.1:0.9:9"}
    beyond_bounds: true
    about: "The vorticity scheme (17 x 16 labels, ten periods): the step against the steepness kA; above kA = 0.6 the wave's own 2D instability (lagrangian/README.md) stops every run, after the few e-folds of its linear growth rate that the side panel shows"
  - name: q2-dt-steepness
    solver: lagrangian
    vary: {solvers.lagrangian.levels.0.dt: "2.5e-4:8.0e-3:6:log", initial.gerstner.steepness: "0.1:0.9:9"}
    set: {solvers.lagrangian.scheme: q2, solvers.lagrangian.levels.0.cells: "[32, 8]"}
    beyond_bounds: true
    about: "The Q2 scheme (32 x 8 labels, ten periods): the step against the steepness kA, beside its bounds (label displacement, surface wave, hourglass stiffness) and its stable step (the smallest bound times the cfl over the root of the initial grid distortion); its own surface instability stops it, most runs within a fraction of an e-fold of the wave's (side panel)"
