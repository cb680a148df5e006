name: dam-break-2d-peer
about: The DualSPHysics 5.4 CaseDambreakVal2D benchmark (examples/main/01_DamBreak) as SPH runs it - a 1 m x 2 m column in a 4 m x 3 m tank, Wendland kernel, h = 1.41 dp, alpha = 0.02, Fourtakas delta = 0.1, no shifting, CFL 0.2, c0 = 88.4 m/s, 2 s simulated, output every 0.01 s; levels dp = 0.01, 0.005, 0.0025 m (20 000, 80 000, 320 000 fluid particles)
fluid: {density: 1000.0, sound_speed: 88.4}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, 0.0], [4.0, 3.0]]
  left: wall
  right: wall
  bottom: wall
  top: free_surface
initial:
  column: {box: [[0.0, 0.0], [1.0, 2.0]]}
time: {end: 2.0}
output: {interval: 0.01}
monitor:
  interval: 0.01
reference:
  source: Koshizuka & Oka (1996) Nucl. Sci. Eng. 123:421; Martin & Moyce (1952) Phil. Trans. A 244:312; DualSPHysics 5.4 on this machine, 2 threads - 1.95 M particle-steps/s at dp = 0.01 (67 846 steps in 730 s), 2.11 M at dp = 0.005
  dam_break: both
solvers:
  sph:
    levels: [{spacing: 0.01, cfl: 0.2}, {spacing: 0.005, cfl: 0.2}, {spacing: 0.0025, cfl: 0.2}]
    quick_levels: 0  # a benchmark (parallax bench), not CI-sized
    kernel: wendland_c2
    h_over_dx: 1.41
    artificial_viscosity: 0.02
    delta: 0.1
    regularity: none
    integrator: verlet
checks:
  - metric: particles_leaked
    solver: sph
    kind: health
    below: 0.5
    about: issue 6 - no particle removed or lost over the 2 s (DualSPHysics removes 561 at dp = 0.01); the run-up jet rises above the 3 m walls, to 8 m, and is kept in flight, and what splashes out over the top of a wall is counted in particles_splashed_out and reported
  - metric: particle_steps_per_second
    solver: sph
    kind: benchmark
    level: 0
    above: 3.9e6
    about: issue 6 - at least twice DualSPHysics' 1.95 M particle-steps/s on 2 threads at dp = 0.01 (a benchmark; machine-dependent)
