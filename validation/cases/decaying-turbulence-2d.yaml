name: decaying-turbulence-2d
about: Decaying two-dimensional turbulence in a periodic box of side 2 pi from random-phase vortices with E(k) ~ k^4 exp(-2 (k/k0)^2), k0 = 6, Re = U L / nu = 2094 (U the rms velocity, L = 2 pi / k0); every solver starts from the same field, judged against the pseudo-spectral reference
fluid: {density: 1.0, viscosity: 5.0e-4}
domain:
  box: [[0.0, 0.0], [6.283185307179586, 6.283185307179586]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
initial:
  turbulence: {energy: 0.5, peak_wavenumber: 6, seed: 1}
# Three turnover times L / U. Later, the solutions of two resolutions part as chaos amplifies
# their differences: at t = 5 the spectral solver's 256^2 and 512^2 spectra differ by 9 % in a
# shell (0.055 in log at t = 3), the difference of two realisations rather than of two errors.
time: {end: 3.0, cfl: 0.5}
output: {interval: 1.0}
monitor:
  interval: 0.05
  spectrum: 256
reference:
  source: the spectral solver (validation/spectral), pseudo-spectral with 2/3 dealiasing and IF-RK4, at twice the finest resolution of the others
solvers:
  spectral:
    levels: [{cells: [256, 256]}, {cells: [512, 512]}, {cells: [1024, 1024]}]
    quick_levels: 2
  eulerian:
    levels: [{cells: [128, 128]}, {cells: [256, 256]}, {cells: [512, 512]}]
    quick_levels: 2
  lagrangian:
    # Labels are the initial positions; the run stops (unstable) when cond(dX/da) passes its
    # bound: how long a Lagrangian description lasts in turbulence is the result measured here.
    expect: unstable
    levels: [{cells: [64, 64]}, {cells: [128, 128]}]
    quick_levels: 1
  sph:
    # No artificial viscosity (the fluid's own viscosity by Morris's operator); c0 ten times the
    # largest initial speed (|u|max = 2.7 m/s), a relaxed start as on Taylor–Green.
    levels: [{cells: [128, 128]}, {cells: [256, 256]}]
    quick_levels: 1
    h_over_dx: 2.0
    arrangement: relaxed
    artificial_viscosity: 0.0
    sound_speed_factor: 30
checks:
  - metric: spectrum_error
    solver: spectral
    levels: [0]
    against: spectral
    against_level: 1
    kind: cross
    below: 0.09
    about: "the reference's own convergence - its 256^2 spectrum against its 512^2 one at t = 3, within half the Eulerian solver's bound log 1.2 (measured 0.055; 512^2 against 1024^2 0.0023)"
  - metric: kinetic_energy
    solver: spectral
    levels: [0]
    against: spectral
    against_level: 1
    kind: cross
    below: 1.0e-3
    about: "the reference's energy at 256^2 against 512^2, within a tenth of the Eulerian solver's 1 % (measured 1.2e-4)"
  - metric: enstrophy
    solver: spectral
    levels: [0]
    against: spectral
    against_level: 1
    kind: cross
    below: 5.0e-3
    about: "the reference's enstrophy at 256^2 against 512^2, within a tenth of the Eulerian solver's 5 % (measured 9e-4)"
  - metric: kinetic_energy
    solver: eulerian
    levels: [1]
    against: spectral
    against_level: 1
    kind: cross
    below: 0.01
    about: "issue 23 - the Eulerian solver at 256^2 against the spectral one at 512^2, energy within 1 % at t = 3 (measured 0.13 %; 0.79 % at 128^2, 0.026 % at 512^2)"
  - metric: enstrophy
    solver: eulerian
    levels: [1]
    against: spectral
    against_level: 1
    kind: cross
    below: 0.05
    about: "issue 23 - enstrophy within 5 % at t = 3, the MAC curl at the corners against the spectral one (measured 0.48 %; 7.0 % at 128^2, 0.05 % at 512^2)"
  - metric: spectrum_error
    solver: eulerian
    levels: [1]
    against: spectral
    against_level: 1
    kind: cross
    below: 0.1823
    open: "issue 23's log 1.2 up to k = 42 at 256^2 - measured 0.275 (0.367 at 128^2 up to k = 21, 0.159 at 512^2 up to k = 85); a halved time step changes it by 2 %, so the error is the second-order space discretisation's, shell by shell in one realisation"
    about: "the largest |log(E/E_ref)| over the shells up to a third of the 256^2 cut-off, the Eulerian spectrum sampled on its own faces (no interpolation)"
  - metric: spectrum_error
    solver: eulerian
    levels: [2]
    against: spectral
    against_level: 2
    kind: cross
    below: 0.1823
    about: "issue 23 - log 1.2 met at 512^2 against the spectral 1024^2, up to a third of the 512^2 cut-off (k = 85; measured 0.159)"
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection (max h |div u| / |u|max); the start is divergence-free to round-off by construction, from the stream function at the corners
  - metric: kinetic_energy
    solver: sph
    levels: [0]
    against: spectral
    against_level: 0
    kind: cross
    below: 0.05
    open: "reported (issue 23) - SPH keeps 75 % of the energy at 128^2 particles and 87 % at 256^2 (t = 3) - its dissipation falls at about first order"
    about: "SPH's energy at t = 3 against the spectral reference at the same count of points"
  - metric: spectrum_departure_wavenumber
    solver: sph
    levels: [0]
    against: spectral
    against_level: 0
    kind: cross
    above: 21.3
    open: "reported (issue 23) - the shell where SPH's spectrum leaves the reference's by a factor 2 (measured k = 8 at 128^2, 14 at 256^2), against a third of its own cut-off (k = 21 at 128^2)"
    about: "the first shell k where E_sph / E_ref leaves [1/2, 2], looking up to SPH's cut-off pi / dx"
  - metric: numerical_dissipation_fraction
    solver: spectral
    kind: residual
    below: 1.0e-4
    above: -1.0e-4
    about: "the reference's energy budget closes - the energy lost equals the time integral of 2 nu Z to the trapezoidal rule's error on the 0.05 s monitor (measured 5e-6 at 256^2); its dealiased Galerkin convection conserves energy exactly"
  - metric: distortion_time
    solver: lagrangian
    levels: [0]
    against: lagrangian
    against_level: 1
    below: 0.05
    about: "how long labels last in this turbulence - cond(dX/da) passes 50 at t = 0.203 s with 64^2 labels and 0.199 s with 128^2 (2 % apart; about 1.4 / w_rms, a fifth of the turnover time L / U): a property of the flow's strain, converged in the label spacing, not a failure of the run"
