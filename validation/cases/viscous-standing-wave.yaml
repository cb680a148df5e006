name: viscous-standing-wave
about: A small standing gravity wave on water (nu = 0.01 m^2/s) under a light fluid of the same kinematic viscosity, in a periodic tank one wavelength wide; the amplitude against Prosperetti's initial-value solution over about 5 periods (the free-surface test of Gerris and Basilisk)
# Prosperetti's solution holds for two fluids of one kinematic viscosity (beta = rho_l rho_u /
# (rho_l + rho_u)^2 = 1.2e-3 here) in unbounded layers: the slip walls a wavelength above and below
# change the frequency by 1 - tanh(2 pi) = 7e-6. T = 2 pi / sqrt(g k (rho_l - rho_u) / (rho_l +
# rho_u)) = 0.8014 s; nu k^2 / omega0 = 0.05, so the wave loses 94 % of its amplitude by t = 4.
fluid: {density: 1000.0, viscosity: 0.01, above: {density: 1.2, viscosity: 0.01}}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, -1.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: {wall: {slip: true}}
  top: {wall: {slip: true}}
initial:
  standing_wave: {level: 0.0, amplitude: 0.01, wavelength: 1.0}
time: {end: 4.0}
output: {interval: 0.2}
monitor: {interval: 0.01}
reference:
  source: Prosperetti (1981) Phys. Fluids 24:1217, the initial-value solution for two fluids of equal kinematic viscosity (core/analytic/standing_wave.h)
solvers:
  eulerian:
    # 32, 64 and 128 cells per wavelength; the explicit viscous step, 1 / (4 nu_eff sum 1/h^2)
    # with nu_eff = 2 nu near the surface, sets dt ~ h^2.
    levels: [{cells: [32, 64]}, {cells: [64, 128]}, {cells: [128, 256]}]
    quick_levels: 2
checks:
  - metric: amplitude_error_max
    solver: eulerian
    levels: [1]
    below: 0.01
    open: "issue 26's 1 % of the initial amplitude over 5 periods at 64 cells per wavelength - measured 0.0167 (0.0753 at 32, 0.0028 at 128), the largest at a crest (t = 1.74 s at 32 and 64 cells, 0.73 s at 128): the computed wave is damped less than Prosperetti's (its peaks stand higher, its phase keeps), and the 1 % is reached near 80 cells per wavelength"
    about: the largest |a(t) - a_Prosperetti(t)| / a0 over the run, a(t) the cos(kx) mode of the liquid's height from the volume fraction
  - metric: amplitude_error_max
    solver: eulerian
    order: 1.9
    about: "issue 26 - second order: the amplitude history's largest error converges at 2.38 fitted over 32, 64 and 128 cells per wavelength (2.17, then 2.59; the quick report's 32 and 64 give 2.17). With the arithmetic mixture of the viscosity in the edges' cells it was 1.86 (eulerian/two_phase.h)"
  - metric: liquid_volume_error
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: issue 26 - the water's volume conserved to 1e-10 relative (Weymouth & Yue's split advection is exactly conservative for a solenoidal velocity; measured 3e-15)
  - metric: volume_fraction_overshoot
    solver: eulerian
    kind: residual
    below: 1.0e-12
    about: issue 26 - c stays in [0, 1] to 1e-12 (the scheme is bounded below CFL 1/2; measured 3e-15)
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / U, with the variable-density Poisson solve stopping at the option divergence_tolerance (1e-11)
