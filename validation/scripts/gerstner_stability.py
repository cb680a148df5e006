#!/usr/bin/env python3
"""Linear stability of Gerstner's wave to two-dimensional perturbations, in particle labels.

An eigenvalue computation independent of the label solver's time stepping. The Lagrangian
equations as the vorticity scheme writes them (continuity J = J0, the 2D Cauchy invariant, and on
the surface p = p_atm through the tangential momentum balance X_a X_tt + Y_a (Y_tt + g) = 0; the
bottom label line on the exact orbits, free to slide along them) are linearised about the exact
wave. In labels moving with the wave, s = a - c t, the wave is steady, so a perturbation
(xi, eta)(s, b) e^(lambda t) obeys a quadratic eigenproblem (K + lambda C + lambda^2 M) q = 0 with
t-independent coefficients. Re(lambda) > 0 is a growing mode; a neutral wave has every lambda on
the imaginary axis.

Discretisation: Fourier-Galerkin in s (na odd; the base state's products with a perturbation are
formed on 2 na + 1 points and projected back onto the na modes, so the discrete operator keeps the
continuous translation symmetry that the moving frame relies on; nodal collocation would alias the
top mode and break it), Chebyshev in b (nb + 1 Lobatto nodes), with the interior equations at nb
rows between them:
  legendre - the Legendre-Gauss points (default),
  gauss    - the Chebyshev-Gauss points (the label solver's rows).
A growth rate that both row choices give, converged in na and nb, with an eigenvector whose
Fourier and Chebyshev coefficients decay, belongs to the continuous equations. At kA = 0.9, 17
modes in s are too few for the crest mode: 15.12 1/s on 17 x 48, against 16.14 on 25 x 48 and
16.229 on 33 x 48, where gerstner_stability_fd.py (finite differences, no shared discretisation)
converges to 16.228 (lagrangian/README.md).

A Bloch factor e^(i p s) (--bloch P) admits perturbations longer than the wave (subharmonics).
Usage: gerstner_stability.py [--steepness 0.9 0.6 ...] [--grids 17x32 ...] [--collocation legendre gauss]
                             [--depth H] [--bloch P] [--json FILE] [--figure FILE]
"""
import argparse
import json
import math
import sys

import numpy as np


def fourier_derivative(n, length):
    """d/ds on n equispaced periodic nodes (n odd), as a dense matrix."""
    k = np.fft.fftfreq(n, d=length / n) * 2.0 * math.pi
    eye = np.eye(n)
    return np.real(np.fft.ifft(1j * k[:, None] * np.fft.fft(eye, axis=0), axis=0))


def chebyshev(nb, depth):
    """Lobatto nodes b_0 = -depth (bottom) .. b_nb = 0 (surface) and d/db on them."""
    x = -np.cos(np.pi * np.arange(nb + 1) / nb)  # -1 .. 1, increasing
    c = np.ones(nb + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(nb + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(nb + 1))
    d -= np.diag(d.sum(axis=1))
    b = 0.5 * depth * (x - 1.0)
    return b, d * (2.0 / depth), x


def interpolation(x_nodes, x_to):
    """Barycentric Lagrange interpolation from the Lobatto nodes to the points x_to."""
    n = len(x_nodes) - 1
    w = (-1.0) ** np.arange(n + 1)
    w[0] *= 0.5
    w[-1] *= 0.5
    m = np.zeros((len(x_to), n + 1))
    for r, xr in enumerate(x_to):
        diff = xr - x_nodes
        hit = np.isclose(diff, 0.0, atol=1e-15)
        if hit.any():
            m[r, np.argmax(hit)] = 1.0
            continue
        t = w / diff
        m[r] = t / t.sum()
    return m


def operators(steepness, na, nb, collocation="legendre", bloch=0.0, wavelength=1.0, depth=1.0, g=9.81):
    """K, C, M of the quadratic eigenproblem on q = (xi, eta) at the nodes (index i (nb+1) + j)."""
    k = 2.0 * math.pi / wavelength
    omega = math.sqrt(g * k)
    c = omega / k
    amp = steepness / k
    ds = fourier_derivative(na, wavelength) + 1j * bloch * np.eye(na)
    b, db, x = chebyshev(nb, depth)

    if collocation == "gauss":
        xg = -np.cos(np.pi * (2 * np.arange(nb) + 1) / (2 * nb))
    elif collocation == "legendre":
        xg = np.polynomial.legendre.leggauss(nb)[0]
    else:
        raise ValueError(f"collocation must be legendre or gauss, not {collocation}")
    rows = interpolation(x, np.sort(xg))  # the nodes' values at the equations' rows
    b_rows = rows @ b

    eye_a = np.eye(na)
    S = np.kron(ds, np.eye(nb + 1))  # d/ds at the nodes
    B = np.kron(eye_a, db)  # d/db at the nodes

    # Products of the base state (Fourier modes 0 and 1 in s) with a perturbation (modes up to
    # n_max = (na - 1) / 2): exact on 2 na + 1 points, then projected back onto the na modes.
    nf = 2 * na + 1
    sf = wavelength * np.arange(nf) / nf
    kk = np.rint(np.fft.fftfreq(na, 1.0 / na)).astype(int)
    fine = np.exp(2j * math.pi * np.outer(np.arange(nf), kk) / nf)  # modes -> fine points
    modes = np.exp(-2j * math.pi * np.outer(kk, np.arange(na)) / na) / na  # nodes -> modes
    interp = fine @ modes
    project = np.linalg.pinv(interp)  # fine points -> the na modes -> nodes

    def base(bb):
        """Base-state label derivatives at the points (s_f, bb_m), flattened (f, m)."""
        th = k * sf[:, None] + 0.0 * bb[None, :]
        e = amp * np.exp(k * bb)[None, :]
        return {
            "xa": 1.0 - k * e * np.cos(th), "xb": -k * e * np.sin(th),
            "ya": -k * e * np.sin(th), "yb": 1.0 + k * e * np.cos(th),
            # velocities U = omega e cos, V = omega e sin, and their s and b derivatives
            "ua": -omega * k * e * np.sin(th), "ub": omega * k * e * np.cos(th),
            "va": omega * k * e * np.cos(th), "vb": omega * k * e * np.sin(th),
            "xtt": omega**2 * e * np.sin(th), "ytt": -omega**2 * e * np.cos(th) + g,
        }

    def points(r):
        """For the row points r (nr x (nb + 1)): the nodes -> their fine points, and back."""
        eye_r = np.eye(r.shape[0])
        return np.kron(interp, eye_r) @ np.kron(eye_a, r), np.kron(project, eye_r)

    def term(f, key, pts, op):
        """coefficient(key) x (op q) at the row points, as a matrix on the nodes."""
        to_fine, back = pts
        return back @ (f[key].ravel()[:, None] * (to_fine @ op))

    n = na * (nb + 1)
    S2 = S @ S
    blocks_k, blocks_c, blocks_m = [], [], []

    def add(kk, cc=None, mm=None):
        rows = kk.shape[0]
        blocks_k.append(kk)
        blocks_c.append(cc if cc is not None else np.zeros((rows, 2 * n)))
        blocks_m.append(mm if mm is not None else np.zeros((rows, 2 * n)))

    # continuity: delta J = xi_s Y_b + X_s eta_b - xi_b Y_s - X_b eta_s
    f, r = base(b_rows), points(rows)
    add(np.hstack([term(f, "yb", r, S) - term(f, "ya", r, B), term(f, "xa", r, B) - term(f, "xb", r, S)]))

    # invariant: delta of u_s X_b - u_b X_s + v_s Y_b - v_b Y_s, u' = (lambda - c d/ds) xi
    lam1 = np.hstack([term(f, "xb", r, S) - term(f, "xa", r, B), term(f, "yb", r, S) - term(f, "ya", r, B)])
    lam0 = np.hstack([
        -c * (term(f, "xb", r, S2) - term(f, "xa", r, B @ S)) + term(f, "ua", r, B) - term(f, "ub", r, S),
        -c * (term(f, "yb", r, S2) - term(f, "ya", r, B @ S)) + term(f, "va", r, B) - term(f, "vb", r, S),
    ])
    add(lam0, lam1)

    # surface: xi_s X_tt + X_s D^2 xi + eta_s (Y_tt + g) + Y_s D^2 eta, D = lambda - c d/ds
    top = np.zeros((1, nb + 1))
    top[0, nb] = 1.0
    f, top = base(np.array([0.0])), points(top)
    eye_n = np.eye(n)
    add(
        np.hstack([term(f, "xtt", top, S) + c**2 * term(f, "xa", top, S2),
                   term(f, "ytt", top, S) + c**2 * term(f, "ya", top, S2)]),
        np.hstack([-2.0 * c * term(f, "xa", top, S), -2.0 * c * term(f, "ya", top, S)]),
        np.hstack([term(f, "xa", top, eye_n), term(f, "ya", top, eye_n)]),
    )

    # bottom: the label line b = -depth moves on the exact orbits, eta = 0
    bot = np.zeros((1, nb + 1))
    bot[0, 0] = 1.0
    add(np.hstack([np.zeros((na, n)), np.kron(eye_a, bot)]))

    K, C, M = (np.vstack(blk).astype(complex) for blk in (blocks_k, blocks_c, blocks_m))
    assert K.shape == (2 * n, 2 * n), K.shape
    return K, C, M, omega


def eigenvalues(K, C, M, shift=0.37):
    """Finite eigenvalues of (K + lambda C + lambda^2 M) q = 0, by shift-invert of the linearisation."""
    n = K.shape[0]
    eye = np.eye(n)
    zero = np.zeros((n, n))
    A = np.block([[zero, eye], [-K, -C]])
    Bm = np.block([[eye, zero], [zero, M]])
    mu = np.linalg.eigvals(np.linalg.solve(A - shift * Bm, Bm))
    finite = np.abs(mu) > 1e-10
    return shift + 1.0 / mu[finite]


def growth(steepness, na, nb, collocation="legendre", bloch=0.0, depth=1.0):
    """The eigenvalues sorted by decreasing real part, and the wave's frequency."""
    K, C, M, omega = operators(steepness, na, nb, collocation, bloch, depth=depth)
    lam = eigenvalues(K, C, M)
    # The singular M (lambda^2 acts on the surface rows only) leaves eigenvalues at infinity,
    # which the shift-invert returns as |lambda| ~ 1/round-off: keep what lies within a bound far
    # above the fastest resolved surface wave, sqrt(g k_max) << 1e3 omega on any grid used here.
    lam = lam[np.isfinite(lam) & (np.abs(lam) < 1e3 * omega)]
    order = np.argsort(-lam.real)
    return lam[order], omega


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steepness", type=float, nargs="+", default=[0.3, 0.6, 0.7, 0.8, 0.9])
    ap.add_argument("--grids", nargs="+", default=["17x16", "25x24"])
    ap.add_argument("--collocation", nargs="+", default=["legendre"], choices=["legendre", "gauss"])
    ap.add_argument("--bloch", type=float, default=0.0, help="Bloch wavenumber p (1/m); 0 = superharmonic")
    ap.add_argument("--depth", type=float, default=1.0, help="depth of the bottom label line, in wavelengths")
    ap.add_argument("--top", type=int, default=3, help="eigenvalues listed per case")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--figure", help="growth rate against steepness (PNG)")
    args = ap.parse_args()

    results = []
    for ka in args.steepness:
        if not 0.0 <= ka < 1.0:
            sys.exit(f"gerstner_stability: steepness {ka} outside [0, 1): the wave's crest is a cusp at kA = 1")
        for grid in args.grids:
            na, nb = (int(v) for v in grid.lower().split("x"))
            if na % 2 == 0:
                sys.exit(f"gerstner_stability: grid {grid}: na must be odd (Fourier nodes)")
            for col in args.collocation:
                lam, omega = growth(ka, na, nb, col, args.bloch, args.depth)
                top = lam[: args.top]
                results.append({"steepness": ka, "na": na, "nb": nb, "collocation": col,
                                "bloch": args.bloch, "depth": args.depth, "omega": omega,
                                "growth_rate": float(top[0].real),
                                "leading": [[float(z.real), float(z.imag)] for z in top]})
                listed = ", ".join(f"{z.real:+.4f}{z.imag:+.3f}i" for z in top)
                print(f"kA {ka:.2f}  {na:3d} x {nb:<3d} {col:8s} max Re(lambda) = {top[0].real:9.4f} 1/s"
                      f"  ({top[0].real / omega:7.4f} omega)   leading: {listed}", flush=True)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=1)
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        for grid in args.grids:
            for col in args.collocation:
                pts = [(r["steepness"], r["growth_rate"] / r["omega"]) for r in results
                       if f"{r['na']}x{r['nb']}" == grid.lower() and r["collocation"] == col]
                ax.semilogy(*zip(*pts), "o-", label=f"{grid}, {col} rows")
        ax.set_xlabel("steepness kA")
        ax.set_ylabel("largest growth rate Re(lambda) / omega")
        ax.set_title(f"Gerstner's wave, 2D perturbations, depth {args.depth:g} wavelengths")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.figure, dpi=120)


if __name__ == "__main__":
    main()
