name: taylor-green-3d-re1600
about: Brachet's Taylor–Green vortex at Re = U L / nu = 1600 in the periodic box [0, 2 pi]^3 (U = 1, L = 1 / k = 1), from the laminar vortex through transition to decaying turbulence at t = 20; judged against the 512^3 pseudo-spectral DNS of the International Workshop on High-Order CFD Methods (dissipation peak 0.012858 at t = 8.97)
fluid: {density: 1.0, viscosity: 6.25e-4}
domain:
  box: [[0.0, 0.0, 0.0], [6.283185307179586, 6.283185307179586, 6.283185307179586]]
  left: periodic
  right: periodic
  bottom: periodic
  top: periodic
  back: periodic
  front: periodic
initial:
  taylor_green_3d: {velocity: 1.0}
time: {end: 20.0, cfl: 0.5}
output: {interval: 5.0}
monitor:
  interval: 0.05
  # The spectra at t = 8 and 9, about the dissipation peak (t = 8.97), on each solver's own grid
  # (SPH: on the 64^3 sample grid by Shepard interpolation), and of the final state.
  spectrum: 64
  spectrum_times: [8, 9]
reference:
  source: pseudo-spectral DNS on 512^3 (spectral_Re1600_512.gdiag of the International Workshop on High-Order CFD Methods; validation/reference/tgv_re1600_spectral512.csv), -dE/dt of the kinetic energy per unit volume
solvers:
  spectral:
    levels: [{cells: [32, 32, 32]}, {cells: [64, 64, 64]}, {cells: [128, 128, 128]}]
    quick_levels: 1
  eulerian:
    # 160^3 (2.4 GB, about an hour on one core) is where the second-order scheme meets the 5 %
    # on the dissipation peak.
    levels: [{cells: [32, 32, 32]}, {cells: [64, 64, 64]}, {cells: [128, 128, 128]},
             {cells: [160, 160, 160]}]
    quick_levels: 1
    # The box is periodic every way and uniform: the FFT Poisson solve (slabs along z), 1.7 times
    # faster than the multigrid at 64^3.
    pressure_solver: fft
  sph:
    levels: [{cells: [16, 16, 16]}, {cells: [32, 32, 32]}, {cells: [64, 64, 64]}]
    quick_levels: 1
    # The fluid's own viscosity (Morris's operator), no artificial viscosity; a relaxed start: a
    # lattice's rows break up at t ~ 1 in a burst of dissipation twice the DNS's peak (measured
    # 0.030 at 32^3 particles).
    h_over_dx: 1.5
    artificial_viscosity: 0.0
    arrangement: relaxed
checks:
  - metric: numerical_dissipation_fraction
    solver: spectral
    kind: residual
    below: 1.0e-4
    above: -1.0e-4
    about: "the spectral run's energy budget closes - the energy lost equals the time integral of 2 nu Z to the trapezoidal rule's error on the 0.05 s monitor (measured 8e-6 at 32^3, 2.6e-5 at 64^3, 9e-6 at 128^3): its dealiased Galerkin convection does no work, so the run's dissipation is viscosity's alone"
  - metric: divergence_max
    solver: eulerian
    kind: residual
    below: 1.0e-10
    about: the divergence after every projection, max h |div u| / |u|max (the FFT solve is exact to round-off; the start, Brachet's field on the faces, is discretely divergence-free)
  - metric: enstrophy_error_laminar
    solver: spectral
    levels: [0]
    below: 0.03
    about: "the laminar start (t <= 3) against the DNS, the spectral run at 32^3 - guards the measured 0.020 (0.0028 at 64^3, 1.2e-4 at 128^3: spectral convergence)"
  - metric: enstrophy_error_laminar
    solver: eulerian
    levels: [0]
    below: 0.15
    about: "the laminar start (t <= 3) against the DNS, the Eulerian run at 32^3 - guards the measured 0.108, the MAC curl's h^2 error on a flow whose scales shrink by t = 3 (0.038 at 64^3, 0.0115 at 128^3)"
  - metric: enstrophy_error_laminar
    solver: eulerian
    levels: [1, 2, 3]
    order: 1.9
    open: "issue 27's second order on the laminar part - measured 1.74 over 64^3, 128^3 and 160^3 (1.51 from 32^3 to 64^3, 1.72 to 128^3, 1.84 to 160^3): at t = 3 the flow has left the coarser grids' asymptotic range and the order rises towards 2; at t = 1 it is 2.00 and 2.04"
    about: "the enstrophy's largest relative error against the DNS over t <= 3, where the vortex is still laminar"
  - metric: enstrophy_error_laminar
    solver: sph
    levels: [0, 1, 2]
    order: 1.0
    about: "SPH's enstrophy (the curl of the renormalised kernel gradient, sph/vorticity.h) against the DNS over t <= 3 - guards the measured first order, 0.695, 0.380, 0.161 at 16^3, 32^3, 64^3 particles (fitted 1.06): its own dissipation, 88 % of -dE/dt at the peak at 64^3 (numerical_dissipation_at_peak), takes the enstrophy down with the energy"
  - metric: kinetic_energy_at_t5
    solver: eulerian
    levels: [0]
    against: spectral
    against_level: 0
    kind: cross
    below: 0.01
    about: "issue 27 - the Eulerian solver against the spectral one on the same 32^3 grid, the energy within 1 % at t = 5 (where the difference over t <= 5 is largest; measured 0.48 %)"
  - metric: kinetic_energy_at_t5
    solver: eulerian
    levels: [1]
    against: spectral
    against_level: 1
    kind: cross
    below: 0.01
    about: "issue 27 - the same at 64^3 (measured 0.24 %)"
  - metric: kinetic_energy_at_t5
    solver: eulerian
    levels: [2]
    against: spectral
    against_level: 2
    kind: cross
    below: 0.01
    about: "issue 27 - the same at 128^3 (measured 0.07 %)"
  - metric: dissipation_peak_error
    solver: spectral
    levels: [2]
    below: 0.1
    about: "the spectral run's own peak against the DNS at 128^3 - the resolution's error, measured +7.0 % (0.013757 at t = 8.91): with the 2/3 rule it keeps k <= 42, k_max eta = 0.5 at the peak (eta = (nu^3/eps)^(1/4) = 0.0117), half a resolved DNS's; energy piles up below the cut-off and raises the enstrophy (+4.2 % at 64^3, -39 % at 32^3)"
  - metric: dissipation_peak_error
    solver: eulerian
    levels: [3]
    below: 0.05
    about: "issue 27 - the peak of -dE/dt against the DNS's 0.012858 within 5 % at 160^3 (measured +1.6 %, 0.013060 at t = 8.69); 128^3 misses it, +6.1 % as the spectral run's +7.0 % there (the cut-off both share), 64^3 -7.2 %, 32^3 -30 %"
  - metric: dissipation_peak_time_error
    solver: eulerian
    levels: [3]
    below: 0.2
    open: "issue 27's 0.2 - measured 0.29 at 160^3 (peak at t = 8.69 against 8.97), 0.36 at 128^3, 0.63 at 64^3, 0.82 at 32^3 (late there)"
    about: "when -dE/dt peaks against the DNS's t = 8.97 (time units)"
  - metric: dissipation_error_max
    solver: eulerian
    levels: [3]
    below: 0.1
    open: "issue 27's 10 % - measured 0.112 at 160^3, 0.130 at 128^3, 0.181 at 64^3, 0.324 at 32^3"
    about: "the largest |eps - eps_DNS| over the monitor's times up to t = 20, over the DNS peak"
  - metric: kinetic_energy_at_t5
    solver: sph
    levels: [2]
    against: spectral
    against_level: 1
    kind: cross
    below: 0.05
    open: "reported (issue 27) - SPH at 64^3 particles against the spectral run at 64^3: 0.1101 against 0.1186 at t = 5 (7.2 % below; 0.1029 at 32^3 and 0.0906 at 16^3 against the spectral 0.1192); by t = 5 SPH has lost 0.0149 of the 0.125 (0.0221, 0.0344), the DNS 0.0066: 56 % (70 %, 81 %) of its decay is its own numerical dissipation"
    about: "SPH's energy at t = 5 against the spectral reference at the same count of points"
  - metric: dissipation_peak_error
    solver: sph
    levels: [2]
    below: 0.05
    open: "reported (issue 27) - measured +7.2 % at 64^3 particles, but at t = 6.64, 2.33 before the DNS's (+23.7 % at t = 6.46 with 32^3, +4.5 % at t = 6.24 with 16^3); dissipation_error_max 0.59, 0.80, 0.72: the peak's height is not its shape"
    about: "the peak of -dE/dt of SPH's kinetic energy against the DNS's"
  - metric: spectrum_error_t9
    solver: eulerian
    levels: [0]
    against: spectral
    against_level: 0
    kind: cross
    below: 0.405
    about: "issue 27 - the Eulerian spectrum at t = 9 against the spectral one on the same 32^3 grid, within a factor 1.5 (log 1.5) up to a third of the cut-off (k = 5; measured 0.221, a factor 1.25)"
  - metric: spectrum_error_t9
    solver: eulerian
    levels: [2]
    against: spectral
    against_level: 2
    kind: cross
    below: 0.405
    open: "issue 27's factor 1.5 up to k = 20 at 128^3 - measured 0.445 (a factor 1.56, at the shell k = 16; 1.54 at t = 8); at 64^3 a factor 2.38 at k = 7 up to k = 10. The Taylor–Green shells hold few modes (its symmetries), so one shell's ratio moves with the small shift in time of the Eulerian run's transition (its dissipation peaks 0.36 early at 128^3)"
    about: "the Eulerian spectrum at t = 9 against the spectral one at 128^3, shell by shell up to a third of the cut-off (k = 21)"
  - metric: spectrum_departure_wavenumber_t9
    solver: sph
    levels: [2]
    against: spectral
    against_level: 1
    kind: cross
    above: 10.7
    open: "reported (issue 27) - measured k = 1 at 64^3 particles: SPH's particle noise puts 1e-5 of energy in the shell the flow's symmetry keeps empty (the spectral run: round-off); from k = 2 on its spectrum leaves the reference's at k = 6, against a third of the 64^3 cut-off (k = 10.7)"
    about: "the first shell k where E_sph / E_ref leaves [1/2, 2] at t = 9, SPH sampled on the 64^3 grid by Shepard interpolation"
