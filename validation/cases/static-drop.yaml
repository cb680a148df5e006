name: static-drop
about: A 2D drop at rest in a lighter fluid without gravity - the pressure jump across its surface against Laplace's sigma / R and the spurious currents of the discrete surface tension (the balanced-force CSF with height-function curvature)
# Densities 1 and 0.1, one kinematic viscosity 0.01, sigma = 1, R = 0.2 in a unit box of slip
# walls: the Laplace number sigma rho D / mu^2 = 4000; the capillary time sqrt(rho R^3 / sigma) =
# 0.089 s, the run 5.6 of them; the capillary speed sigma / mu = 100 m/s is the velocity scale.
fluid: {density: 1.0, viscosity: 0.01, above: {density: 0.1, viscosity: 0.01}, surface_tension: 1.0}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: {wall: {slip: true}}
  right: {wall: {slip: true}}
  bottom: {wall: {slip: true}}
  top: {wall: {slip: true}}
initial:
  drop: {center: [0.5, 0.5], radius: 0.2}
time: {end: 0.5}
output: {interval: 0.1}
monitor: {interval: 0.01}
reference:
  source: Laplace's law, p_in - p_out = sigma / R in 2D; the static drop of Brackbill, Kothe & Zemach (1992), Francois et al. (2006) and Popinet (2009)
solvers:
  eulerian:
    # R = 3.2, 6.4 and 12.8 cells.
    levels: [{cells: [16, 16]}, {cells: [32, 32]}, {cells: [64, 64]}]
    quick_levels: 2
checks:
  - metric: laplace_pressure_error
    solver: eulerian
    order: 1.9
    about: "issue 26 - the pressure jump between the drop's centre and the box's corner against sigma / R converges at second order (measured 0.053, 0.013, 0.0029 at R = 3.2, 6.4, 12.8 cells: orders 2.04, 2.17), the height functions' curvature error"
  - metric: laplace_pressure_error
    solver: eulerian
    levels: [1]
    below: 0.02
    about: "the jump within 2 % of sigma / R at R = 6.4 cells - guards the measured 1.3 %"
  - metric: capillary_number_max
    solver: eulerian
    below: 1.0e-5
    about: "issue 26 - the spurious currents: the largest |u| mu / sigma at t = 0.5 s (5.6 capillary times) stays below 1e-5 - measured 2.4e-6, 2.5e-6, 5.7e-7 at R = 3.2, 6.4, 12.8 cells: the surface force and the pressure gradient differenced alike (balanced force) leave only the curvature's error to drive a flow"
  - metric: liquid_volume_error
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the drop's volume to 1e-10 relative (measured 6e-13 to 1.2e-11, the projection's divergence tolerance relative to the capillary speed 100 m/s)
  - metric: volume_fraction_overshoot
    solver: eulerian
    kind: residual
    below: 1.0e-12
    about: c stays in [0, 1] to 1e-12 (measured 4e-15)
