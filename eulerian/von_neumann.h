#pragma once
// The von Neumann analysis of the eulerian solver's time scheme for the linearised momentum
// equation on a uniform grid: second-order central (skew-symmetric) convection by Adams–Bashforth
// 2 at a constant step, diffusion by Crank–Nicolson. A Fourier mode of phase theta per cell has
//   z = i C sin(theta)                  (convection, C = dt sum_a |u_a| / h: the Courant number)
//   d = -(4 C / Re_h) sin^2(theta / 2)   (diffusion, Re_h = (sum_a |u_a|) h / nu: the cell
//                                         Reynolds number; the flow along one axis, the mode
//                                         along it: the least damped case for a given C)
// and its amplification factors G are the roots of
//   (1 - d/2) G^2 - (1 + 3z/2 + d/2) G + z/2 = 0.
// AB2 grows weakly on the imaginary axis, |G| ~ 1 + C^4 sin^4(theta) / 4 without diffusion, so the
// scheme is strictly stable (|G| <= 1 for every mode) only below a Courant number that falls with
// Re_h: 1.17 at Re_h = 1, 0.63 at 16, 0.38 at 100, 0.19 at 1000, 0 inviscid. Above it the
// growth per step is tiny near the limit, so a run of finitely many steps may end before it shows.
namespace parallax::eulerian {

// The largest |G| over theta in (0, pi] at Courant number `courant` and cell Reynolds number
// `cell_reynolds` (infinite: inviscid).
double ab2_cn_amplification(double courant, double cell_reynolds);
// The largest Courant number with |G| <= 1 + 1e-12 (round-off) for every mode, by bisection to
// 1e-6, capped at 4; inviscid it is (4e-12)^(1/4) = 1.4e-3, where C^4/4 reaches that allowance.
double ab2_cn_courant_limit(double cell_reynolds);

// Above the strict limit a run of finitely many steps may still end before the growth shows. The
// finite-run limit: the Courant number C at which the worst mode, seeded at round-off (1e-16 of
// the flow), has grown e^38 times (to sqrt(10) of the flow: the energy guard's factor 10) by the
// end of a run whose length in advective times is `rate_time` = T max(sum_a |u_a| / h_a), over its
// T R / C steps: (T R / C) ln |G|max(C) = 38. At least the strict limit; capped at 4.
double ab2_cn_run_limit(double cell_reynolds, double rate_time);

}  // namespace parallax::eulerian
