name: taylor-green-2d
about: Decaying Taylor–Green vortex on a periodic unit box, Re = U L / nu = 100 (exact solution of 2D Navier–Stokes)
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
initial:
  taylor_green: {velocity: 1.0}
time: {end: 1.0, cfl: 0.5}
output: {interval: 0.1}
monitor:
  interval: 0.005
  probes: {diagonal: [0.125, 0.125]}  # u = -v = U/2 e^{-2 nu k^2 t}; (0.25, 0.25) stagnates
reference:
  source: analytic (Taylor & Green 1937); u = -U cos kx sin ky exp(-2 nu k^2 t)
solvers:
  exact:
    levels: [{cells: [32, 32]}, {cells: [64, 64]}]
  lagrangian:
    # Labels are the initial positions; the run stops (unstable) when cond(dX/da) passes 50 at the
    # hyperbolic points, analytically at t = 0.3573 s (tests/lagrangian/test_taylor_green.cpp).
    # That stop is the method's measured result here, not a failure: bench and report expect it.
    expect: unstable
    levels: [{cells: [16, 16]}, {cells: [32, 32]}]
  eulerian:
    levels: [{cells: [32, 32]}, {cells: [64, 64]}, {cells: [128, 128]}]
    quick_levels: 3
  sph:
    # A relaxed (glass-like) start: a lattice keeps rows squeezed at the stagnation points until
    # they break up at t ~ 0.1 (sph/packing.h); h = 2 dx gives a disordered arrangement ~50
    # neighbours (the delta-SPH practice, Marrone et al. 2011).
    levels: [{cells: [25, 25]}, {cells: [50, 50]}, {cells: [100, 100]}]
    quick_levels: 3
    h_over_dx: 2.0
    arrangement: relaxed
checks:
  - metric: velocity_error_l2_native
    solver: eulerian
    order: 1.9
    about: second order in space, relative L2 error on the staggered points at t = 1 (32^2, 64^2, 128^2; dt by CFL 0.5, so dt ~ h)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max; a residual - the Poisson solve stops at the option divergence_tolerance (1e-11), so the bound, ten times that, fails only when a projection did not converge
  - metric: kinetic_energy_decay_error
    solver: sph
    level: 2
    below: 0.02
    about: issue 6 - the kinetic energy decays at 4 nu k^2 within 2 % at t = 1 with 100^2 particles (Re = 100, c0 = 10 U)
  - metric: velocity_error_l2
    solver: sph
    order: 1.0
    about: issue 6 - the L2 velocity error (Shepard interpolation on 64^2 points) falls as the particle count rises, 25^2 to 100^2 (at least first order)
  - metric: velocity_difference_l2
    solver: sph
    levels: [2]
    against: eulerian
    below: 1.0e-2
    about: "SPH at 100^2 against the Eulerian solver at 128^2 on the 16^2 sample grid, largest RMS difference over the output times in units of U; guards the measured 5.1e-3 (about half the bound) against regression: SPH's field is 0.77 % off the exact one at t = 1 (velocity_error_l2), the Eulerian's 0.014 %"
  - metric: kinetic_energy_decay_rate
    solver: sph
    levels: [2]
    against: eulerian
    below: 0.02
    about: "the two solvers' energy decay rates agree within what their reference checks allow: issue 6's 2 % on SPH's rate plus the Eulerian's own 0.02 % at 128^2 (measured 0.91 %)"
  - metric: velocity_difference_l2
    solver: lagrangian
    against: eulerian
    below: 1.5e-2
    about: "the label solver (16^2 labels) against the Eulerian solver at 128^2 at the output times before the label grid tangles (0, 0.1, 0.2, 0.3 s; the run stops unstable at 0.36 s as the scene expects); guards the measured 7.7e-3 (about half the bound)"
sweeps:
  - name: dt-viscosity
    solver: eulerian
    vary: {time.dt: "0.010:0.034:13", fluid.viscosity: "1.0e-2:1.0e-5:4:log"}
    set: {time.end: 10, output.interval: 5}
    beyond_bounds: true
    about: "The fixed step against Re = 100 to 1e5 (32^2 cells, 10 s). The vortex's convection is a pure gradient, so round-off alone seeds AB2's growth; the edge is where it reaches the flow's size by the end, the solver's bound 'AB2/CN over the run' (its rate U sum 1/h is twice this vortex's largest sum |u_a|/h, which halves the step it predicts)"
  - name: sph-h-shifting
    solver: sph
    vary: {solvers.sph.h_over_dx: "1.0:2.5:7", solvers.sph.regularity: [none, shifting]}
    about: "SPH (25^2 particles, Wendland C2, delta-SPH density diffusion 0.1): the smoothing length over the spacing, without and with particle shifting"
  - name: sph-h-kernel
    solver: sph
    vary: {solvers.sph.h_over_dx: "1.0:2.5:7", solvers.sph.kernel: [cubic_spline, wendland_c2, wendland_c4]}
    about: "SPH (25^2 particles): the smoothing length over the spacing for each kernel; the cubic spline pairs above h/dx = 1.5 (Dehnen & Aly 2012), the Wendland kernels do not"
  - name: sph-h-delta
    solver: sph
    vary: {solvers.sph.h_over_dx: "1.0:2.5:7", solvers.sph.delta: [0, 0.1]}
    set: {solvers.sph.regularity: none}
    about: "SPH (25^2 particles, no shifting): the smoothing length over the spacing, without and with delta-SPH density diffusion"
