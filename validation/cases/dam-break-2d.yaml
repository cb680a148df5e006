name: dam-break-2d
about: Collapse of a 1 m x 2 m water column in a 4 m tank (Koshizuka & Oka 1996; Martin & Moyce 1952); surge front position up to T = t sqrt(2g/L) = 2.5
fluid: {density: 1000.0}
gravity: [0.0, -9.81]
domain:
  box: [[0.0, 0.0], [4.0, 3.0]]
  left: wall
  right: wall
  bottom: wall
  top: free_surface
initial:
  column: {box: [[0.0, 0.0], [1.0, 2.0]]}
time: {end: 0.6}
output: {interval: 0.05}
monitor:
  interval: 0.005
reference:
  source: Koshizuka & Oka (1996) Nucl. Sci. Eng. 123:421; Martin & Moyce (1952) Phil. Trans. A 244:312
  dam_break: both
solvers:
  sph:
    # c0 = 20 sqrt(g H) (DualSPHysics' coefsound 20): the surge runs at ~2 sqrt(g H), so c0 ~ 10 U_max.
    levels: [{spacing: 0.02}, {spacing: 0.01}]
    sound_speed_factor: 20
checks:
  - metric: front_position_error_max
    solver: sph
    below: 0.05
    about: issue 6 - surge front within 5 % of Koshizuka & Oka and of Martin & Moyce up to T = 2.5
    open: "issue 6 - not met; measured 0.16 at spacing 0.02 (level 0); OpenFOAM interFoam (VOF) on the same release 0.19 (sph/README.md)"
  - metric: particles_lost
    solver: sph
    kind: health
    below: 0.5
    about: no particle leaves the tank before T = 2.5
sweeps:
  - name: dt-sound-speed
    solver: sph
    vary: {time.dt: "5.0e-5:1.6e-3:6:log", solvers.sph.sound_speed_factor: [5, 10, 20, 40]}
    beyond_bounds: true
    about: "The fixed step against c0 / sqrt(g H) = 5 to 40 (Mach U / c0 about 0.4 to 0.05), spacing 0.02: where the weakly compressible scheme breaks, beside its acoustic bound 0.5 h / (c0 + U)"
