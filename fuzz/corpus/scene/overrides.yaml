name: tg-seed
fluid: {density: 1.0, viscosity: 0.01}
domain:
  box: [[0.0, 0.0], [1.0, 1.0]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
initial:
  taylor_green: {velocity: 1.0}
time: {end: 0.02, cfl: 0.5}
solvers:
  exact:
    levels: [{cells: [4, 4]}]
  lagrangian:
    levels: [{cells: [4, 4]}]
  eulerian:
    levels: [{cells: [4, 4]}]
  sph:
    levels: [{cells: [12, 12]}]
#--set
fluid.viscosity=5e-4
domain.box=[[0,0],[2,1]]
solvers.eulerian.pressure_solver=fft
solvers.lagrangian.scheme=spectral
time.end=0.5
