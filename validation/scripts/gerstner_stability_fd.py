#!/usr/bin/env python3
"""Linear stability of Gerstner's wave to 2D perturbations, by high-order finite differences.

An independent check of validation/scripts/gerstner_stability.py. It solves the same continuous
eigenproblem: the Lagrangian (label) equations linearised about the exact Gerstner wave in labels
moving with it, s = a - c t, where the wave is steady, so that a perturbation (xi, eta)(s, b)
e^(lambda t) obeys (K + lambda C + lambda^2 M) q = 0. The equations are those of the existing
script, copied term by term (not imported): continuity delta J = 0, the linearised 2D Cauchy
invariant with u' = (lambda - c d/ds) xi, on the surface b = 0 the tangential momentum balance
X_s X_tt + Y_s (Y_tt + g) = 0 linearised, and the bottom label line b = -depth on the exact orbits,
free to slide along them (eta = 0). The base state (Gerstner's X, Y, their label derivatives,
velocities and accelerations) is the same closed form, copied.

What differs is the whole discretisation; none of it is shared with gerstner_stability.py
(Fourier-Galerkin in s, Chebyshev in b, equations at Gauss rows) nor with the label solver
(Fourier x Chebyshev, Q2 finite elements):
  s: ns equispaced periodic nodes, centred finite differences of order p (--order, default 6)
     for d/ds and d2/ds2 (weights from Fornberg's algorithm); products with the base state are
     pointwise at the rows. The stencil is the same at every node (translation invariant), and
     the moving-frame operator lambda - c d/ds is formed with the same periodic d/ds.
  b: nb + 1 nodes equispaced in a computational coordinate z in [0, 1], mapped by
     b = -depth sinh(beta (1 - z)) / sinh(beta) (--beta, default 5; beta = 0 gives equispaced b),
     which is fine at the surface, where the steep-wave modes live, and coarse at the bottom
     (surface spacing depth beta / (sinh(beta) nb): 1.1 mm on nb = 64 at beta = 5).
     d/db = (1 / b_z) d/dz with p + 1 point stencils (centred in the interior, one-sided near
     the ends).
  rows (--rows):
     midpoints - (default) continuity and the invariant at the nb cell midpoints z_{j+1/2} of
                 every s node (values and d/dz interpolated there by p + 1 point stencils), the
                 surface condition at the surface node, eta = 0 at the bottom node: 2 ns (nb + 1)
                 equations for 2 ns (nb + 1) unknowns;
     nodes     - continuity and the invariant at the nb - 1 interior nodes, and at each end node
                 continuity together with the boundary condition (the invariant is dropped
                 there).
Eigenvalues: dense (scipy.linalg.eig on the companion linearisation [[0, I], [-K, -C]] against
diag(I, M)) when 2 N <= --dense-max (N = 2 ns (nb + 1)); otherwise sparse shift-invert Arnoldi
(scipy.sparse.linalg.eigs on the same pencil, applied through a sparse LU of K + sigma C + sigma^2
M) at a few real shifts: the real parts of the leading smooth eigenvalues of a dense solve on a
coarse grid (--coarse, --nshift of them) and a fixed ladder (--shifts, default 0.5, 1, 2, 4, 8, 16,
32 1/s), --nev eigenvalues each; never a value taken from the other script.

Filtering. As in gerstner_stability.py, the eigenvalues at infinity that the singular M (lambda^2
acts on the surface rows only) leaves are dropped (|lambda| >= 1e3 omega, or not finite). In
addition, centred differences misrepresent the s modes near the grid scale (their modified
wavenumber is far from the true one, and is 0 at the Nyquist mode), and with pointwise products
those modes grow spuriously, at rates that rise with ns (73 1/s on 24 x 16, 99 1/s on 32 x 24 at
kA = 0.7): the same failure gerstner_stability.py avoids by dealiasing. Each candidate's
eigenvector is therefore checked: fs, the fraction of its energy in s wavenumbers |n| > ns / 4, is
~1 for these modes and below 1e-6 for the resolved ones; a mode with fs > 0.05 is marked grid-scale
(spurious) and is not taken as the leading one. The count and the largest of the rejected modes
above the leading one are printed. A second measure, fb (the norm of the eigenvector's 4th
undivided z-difference over its norm), is reported only: it does not separate the spurious modes
(0.02-2) from the resolved crest mode on a coarse b grid (0.1 at kA = 0.7, nb = 32; 0.04 at
nb = 48), so it is not used to reject.

Results (wavelength 1 m, depth 1 m, g = 9.81, omega = 7.85 1/s; midpoint rows, beta = 5;
leading eigenvalue, real in every case):
  kA   p  32x32    48x48    64x64    96x96     | gerstner_stability.py 17x32, 17x48 (Legendre)
  0.7  6  2.4124   2.4124   2.4124   2.4124    | 2.4124, 2.4124
  0.8  6  5.8357   5.8368   5.8369   5.8370    | 5.8354, 5.8353
  0.9  6  16.498   16.244   16.230   16.228    | 15.245, 15.117
  0.9  8           16.2275  16.2272  16.2274   |
At kA = 0.9 the rate is set by the s resolution (ns = 32, 48, 64, 96 at nb = 64: 16.498, 16.245,
16.230, 16.227; nb = 32, 48, 64, 96 at ns = 64: 16.228, 16.229, 16.230, 16.230; beta = 7 gives
the same to 4 digits), and converges to 16.227. gerstner_stability.py's 15.12 on 17 x 48 is
under-resolved in s: its own discretisation gives 16.59 on 25 x 32, 16.82 on 33 x 32, and (its
operators, eigenvalues by shift-invert Arnoldi) 16.14 on 25 x 48, 16.229 on 33 x 48, with the
next eigenvalues 8.010 and 1.064 + 7.734i, against 8.007 and 1.067 + 7.735i here. Node rows
(--rows nodes) converge more slowly (kA = 0.7: 2.271, 2.401, 2.410 on 32, 48, 64 squared).

Usage:
  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 /usr/bin/python3 \\
      validation/scripts/gerstner_stability_fd.py --steepness 0.7 0.8 0.9 \\
      --grids 32x32 48x48 64x64 96x96 [--order 6] [--rows midpoints nodes] [--beta 5] \\
      [--shifts 2 8 16 32] [--nshift 2] [--json FILE] [--mode-figure FILE]
Grids are NSxNB: ns periodic nodes in s (any ns >= order + 1), nb intervals in b.
--mode-figure writes a PNG with one row per steepness (last grid, first --rows choice) showing the
leading kept eigenvector's amplitude sqrt(|xi|^2 + |eta|^2) (log10 of it over its maximum, from -3
to 0) over the labels (s, b) (crest label marked) and mapped onto the base wave's positions (X, Y)
at t = 0, and prints the mode's decay depth in b (e-folding depth of max over s of the amplitude
from a straight-line fit of its log against b, down to where it falls below 1e-3 of its maximum,
and the 1/e depth read directly), its full width at half maximum in s along the surface and the
position of its maximum relative to the crest.
"""
import argparse
import json
import math
import sys
import time

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def fornberg(x0, x, m):
    """Weights w[k, j] for the k-th derivative (k <= m) at x0 from values at the points x."""
    n = len(x)
    w = np.zeros((m + 1, n))
    w[0, 0] = 1.0
    c1 = 1.0
    c4 = x[0] - x0
    for i in range(1, n):
        mn = min(i, m)
        c2 = 1.0
        c5 = c4
        c4 = x[i] - x0
        for j in range(i):
            c3 = x[i] - x[j]
            c2 *= c3
            if j == i - 1:
                for k in range(mn, 0, -1):
                    w[k, i] = c1 * (k * w[k - 1, i - 1] - c5 * w[k, i - 1]) / c2
                w[0, i] = -c1 * c5 * w[0, i - 1] / c2
            for k in range(mn, 0, -1):
                w[k, j] = (c4 * w[k, j] - k * w[k - 1, j]) / c3
            w[0, j] = c4 * w[0, j] / c3
        c1 = c2
    return w


def periodic_fd(ns, length, order):
    """Centred periodic d/ds and d2/ds2 of the given (even) order on ns equispaced nodes."""
    half = order // 2
    h = length / ns
    offs = np.arange(-half, half + 1)
    w = fornberg(0.0, offs * h, 2)
    d1 = sp.lil_matrix((ns, ns))
    d2 = sp.lil_matrix((ns, ns))
    for i in range(ns):
        for o, w1, w2 in zip(offs, w[1], w[2]):
            d1[i, (i + o) % ns] += w1
            d2[i, (i + o) % ns] += w2
    return d1.tocsr(), d2.tocsr()


def stencil(z, z0, width):
    """Indices of the width nodes of z nearest z0 (a window clamped to the ends)."""
    n = len(z)
    j = int(np.searchsorted(z, z0))
    lo = min(max(j - width // 2, 0), n - width)
    return np.arange(lo, lo + width)


def vertical(nb, depth, beta, order):
    """Nodes b_0 = -depth .. b_nb = 0, and (values, d/db) at the nodes and at the midpoints."""
    z = np.linspace(0.0, 1.0, nb + 1)
    zm = 0.5 * (z[1:] + z[:-1])

    def mapping(zz):
        if beta == 0.0:
            return depth * (zz - 1.0), depth * np.ones_like(zz)
        return (-depth * np.sinh(beta * (1.0 - zz)) / math.sinh(beta),
                depth * beta * np.cosh(beta * (1.0 - zz)) / math.sinh(beta))

    b, bz = mapping(z)
    bm, bzm = mapping(zm)
    width = order + 1
    if nb + 1 < width:
        raise ValueError(f"nb = {nb} too small for order {order}")

    def rows(points, bzp):
        val = np.zeros((len(points), nb + 1))
        der = np.zeros((len(points), nb + 1))
        for r, z0 in enumerate(points):
            idx = stencil(z, z0, width)
            w = fornberg(z0, z[idx], 1)
            val[r, idx] = w[0]
            der[r, idx] = w[1] / bzp[r]
        return val, der

    node_der = rows(z, bz)[1]
    node_val = np.eye(nb + 1)  # exact at the nodes
    mid_val, mid_der = rows(zm, bzm)
    return b, bm, (node_val, node_der), (mid_val, mid_der)


def base(s, b, steepness, k, omega, g):
    """Base-state label derivatives at the points (s_i, b_j), flattened i-major (copied physics).

    Gerstner: X = a - A e^(kb) sin(theta), Y = b + A e^(kb) cos(theta), theta = k s.
    """
    amp = steepness / k
    th = k * s[:, None] + 0.0 * b[None, :]
    e = amp * np.exp(k * b)[None, :] + 0.0 * th
    f = {
        "xa": 1.0 - k * e * np.cos(th), "xb": -k * e * np.sin(th),
        "ya": -k * e * np.sin(th), "yb": 1.0 + k * e * np.cos(th),
        "ua": -omega * k * e * np.sin(th), "ub": omega * k * e * np.cos(th),
        "va": omega * k * e * np.cos(th), "vb": omega * k * e * np.sin(th),
        "xtt": omega**2 * e * np.sin(th), "ytt": -omega**2 * e * np.cos(th) + g,
    }
    return {key: sp.diags(val.ravel()) for key, val in f.items()}


def operators(steepness, ns, nb, order=6, rows="midpoints", beta=5.0, wavelength=1.0,
              depth=1.0, g=9.81):
    """Sparse K, C, M on q = (xi, eta) at the nodes (index i (nb + 1) + j), and omega."""
    k = 2.0 * math.pi / wavelength
    omega = math.sqrt(g * k)
    c = omega / k
    s = wavelength * np.arange(ns) / ns
    ds1, ds2 = periodic_fd(ns, wavelength, order)
    b, bm, (nval, nder), (mval, mder) = vertical(nb, depth, beta, order)
    eye_s = sp.identity(ns, format="csr")
    n = ns * (nb + 1)

    if rows == "midpoints":
        rb, val, der = bm, mval, mder
    elif rows == "nodes":
        rb, val, der = b, nval, nder
    else:
        raise ValueError(f"rows must be midpoints or nodes, not {rows}")
    # operators from the nodes to the row points (s_i, rb_m)
    S = sp.kron(ds1, sp.csr_matrix(val))
    S2 = sp.kron(ds2, sp.csr_matrix(val))
    B = sp.kron(eye_s, sp.csr_matrix(der))
    BS = sp.kron(ds1, sp.csr_matrix(der))
    f = base(s, rb, steepness, k, omega, g)

    # continuity: delta J = xi_s Y_b + X_s eta_b - xi_b Y_s - X_b eta_s
    cont = sp.hstack([f["yb"] @ S - f["ya"] @ B, f["xa"] @ B - f["xb"] @ S])
    # invariant: delta of u_s X_b - u_b X_s + v_s Y_b - v_b Y_s, u' = (lambda - c d/ds) xi
    inv1 = sp.hstack([f["xb"] @ S - f["xa"] @ B, f["yb"] @ S - f["ya"] @ B])
    inv0 = sp.hstack([
        -c * (f["xb"] @ S2 - f["xa"] @ BS) + f["ua"] @ B - f["ub"] @ S,
        -c * (f["yb"] @ S2 - f["ya"] @ BS) + f["va"] @ B - f["vb"] @ S,
    ])
    nr = len(rb)

    # surface (node j = nb): xi_s X_tt + X_s D^2 xi + eta_s (Y_tt + g) + Y_s D^2 eta
    top = sp.csr_matrix(([1.0], ([0], [nb])), shape=(1, nb + 1))
    ft = base(s, np.array([0.0]), steepness, k, omega, g)
    St, S2t, It = (sp.kron(d, top) for d in (ds1, ds2, eye_s))
    surf_k = sp.hstack([ft["xtt"] @ St + c**2 * ft["xa"] @ S2t,
                        ft["ytt"] @ St + c**2 * ft["ya"] @ S2t])
    surf_c = sp.hstack([-2.0 * c * ft["xa"] @ St, -2.0 * c * ft["ya"] @ St])
    surf_m = sp.hstack([ft["xa"] @ It, ft["ya"] @ It])
    # bottom (node j = 0): the label line moves on the exact orbits, eta = 0
    bot = sp.csr_matrix(([1.0], ([0], [0])), shape=(1, nb + 1))
    bott = sp.hstack([sp.csr_matrix((ns, n)), sp.kron(eye_s, bot)])
    zs = sp.csr_matrix((ns, 2 * n))

    if rows == "midpoints":
        zr = sp.csr_matrix((ns * nr, 2 * n))
        K = sp.vstack([cont, inv0, surf_k, bott])
        C = sp.vstack([zr, inv1, surf_c, zs])
        M = sp.vstack([zr, zr, surf_m, zs])
    else:
        # drop the invariant at the end nodes j = 0 and j = nb
        keep = np.array([j not in (0, nb) for _ in range(ns) for j in range(nb + 1)])
        sel = sp.identity(ns * nr, format="csr")[np.flatnonzero(keep)]
        zr = sp.csr_matrix((ns * nr, 2 * n))
        zi = sp.csr_matrix((sel.shape[0], 2 * n))
        K = sp.vstack([cont, sel @ inv0, surf_k, bott])
        C = sp.vstack([zr, sel @ inv1, surf_c, zs])
        M = sp.vstack([zr, zi, surf_m, zs])
    K, C, M = (m.tocsc() for m in (K, C, M))  # real: the base state and the stencils are
    assert K.shape == (2 * n, 2 * n), K.shape
    return K, C, M, omega


def smoothness(vec, ns, nb):
    """(fs, fb) of an eigenvector q = (xi, eta): grid-scale content in s and in b (see the doc)."""
    n = ns * (nb + 1)
    fs_num = fs_den = fb_num = fb_den = 0.0
    cut = ns / 4.0
    kk = np.abs(np.fft.fftfreq(ns, 1.0 / ns))
    for part in (vec[:n], vec[n:2 * n]):
        f = part.reshape(ns, nb + 1)
        spec = np.abs(np.fft.fft(f, axis=0)) ** 2
        fs_num += spec[kk > cut].sum()
        fs_den += spec.sum()
        d4 = np.diff(f, n=4, axis=1)
        fb_num += np.sum(np.abs(d4) ** 2)
        fb_den += np.sum(np.abs(f) ** 2)
    return fs_num / max(fs_den, 1e-300), math.sqrt(fb_num / max(fb_den, 1e-300))


def dense_modes(K, C, M, shift=0.37):
    """All finite eigenvalues and eigenvectors (q part) of the quadratic problem, dense.

    The pencil (A, B) of the linearisation is reduced to the standard real problem
    (A - shift B)^-1 B (the eigenvalues at infinity go to mu = 0).
    """
    n = K.shape[0]
    Kd, Cd, Md = K.toarray(), C.toarray(), M.toarray()
    eye = np.eye(n)
    zero = np.zeros((n, n))
    A = np.block([[zero, eye], [-Kd, -Cd]])
    Bm = np.block([[eye, zero], [zero, Md]])
    mu, vec = scipy.linalg.eig(scipy.linalg.solve(A - shift * Bm, Bm), check_finite=False)
    ok = np.abs(mu) > 1e-10
    return shift + 1.0 / mu[ok], vec[:n, ok]


def sparse_modes(K, C, M, sigma, nev):
    """The nev eigenvalues nearest sigma (real), by shift-invert on the linearised pencil."""
    n = K.shape[0]
    Q = (K + sigma * C + sigma**2 * M).tocsc()
    lu = spla.splu(Q, permc_spec="COLAMD")
    CsM = (C + sigma * M).tocsr()
    Mr = M.tocsr()

    def apply(y):
        # (A - sigma B) z = B y, A = [[0, I], [-K, -C]], B = diag(I, M)
        y1, y2 = y[:n], y[n:]
        z1 = -lu.solve(Mr @ y2 + CsM @ y1)
        return np.concatenate([z1, y1 + sigma * z1])

    op = spla.LinearOperator((2 * n, 2 * n), matvec=apply, dtype=float)
    try:
        mu, vec = spla.eigs(op, k=nev, ncv=max(3 * nev, 40), which="LM", tol=1e-10,
                            maxiter=3000)
    except spla.ArpackNoConvergence as err:  # keep the converged ones (clusters near 0)
        mu, vec = err.eigenvalues, err.eigenvectors
    ok = np.abs(mu) > 1e-14
    return sigma + 1.0 / mu[ok], vec[:n, ok]


def classify(lam, vec, omega, ns, nb, limit=0.05):
    """Finite eigenvalues sorted by decreasing Re, each with (fs, fb) and a smooth flag."""
    keep = np.isfinite(lam) & (np.abs(lam) < 1e3 * omega)
    lam, vec = lam[keep], vec[:, keep]
    order = np.argsort(-lam.real)
    out = []
    for i in order:
        fs, fb = smoothness(vec[:, i], ns, nb)
        out.append((complex(lam[i]), fs, fb, fs <= limit, vec[:, i]))
    return out


def leading(steepness, ns, nb, order, rows, beta, depth, shifts, dense_max, nev, top=8):
    """Classified eigenvalues of one case (dense if small enough, else at the shifts)."""
    K, C, M, omega = operators(steepness, ns, nb, order, rows, beta, depth=depth)
    n = K.shape[0]
    if 2 * n <= dense_max:
        lam, vec = dense_modes(K, C, M)
        method = "dense"
        modes = classify(lam, vec, omega, ns, nb)
    else:
        method = "eigs"
        modes = []
        for sig in shifts:
            lam, vec = sparse_modes(K, C, M, sig, nev)
            modes += classify(lam, vec, omega, ns, nb)
        # merge duplicates found from several shifts
        modes.sort(key=lambda m: -m[0].real)
        merged = []
        for m in modes:
            if not any(abs(m[0] - u[0]) < 1e-7 * max(1.0, abs(m[0])) for u in merged):
                merged.append(m)
        modes = merged
    return modes[:max(top, 1)] if method == "eigs" else modes, omega, method, n


def base_xy(s, b, steepness, k):
    """Gerstner's positions X, Y at the labels (s_i, b_j) at t = 0 (a = s), arrays (ns, nb)."""
    amp = steepness / k
    e = amp * np.exp(k * b)[None, :]
    th = k * s[:, None]
    return s[:, None] - e * np.sin(th), b[None, :] + e * np.cos(th)


def fourier_refine(f, factor):
    """Periodic trigonometric interpolation of f (axis 0) onto factor times as many points."""
    ns = f.shape[0]
    spec = np.fft.fft(f, axis=0)
    out = np.zeros((ns * factor,) + f.shape[1:], dtype=complex)
    half = ns // 2
    if ns % 2:
        out[:half + 1] = spec[:half + 1]
        out[-half:] = spec[-half:]
    else:  # split the Nyquist coefficient
        out[:half] = spec[:half]
        out[-half:] = spec[-half:]
        out[half] = 0.5 * spec[half]
        out[-half] = 0.5 * spec[half]
    return np.fft.ifft(out, axis=0) * factor


def mode_shape(vec, ns, nb, steepness, depth, beta, order, wavelength=1.0, fit_floor=1e-3):
    """Amplitude of one eigenvector on the label grid and the numbers that describe it."""
    k = 2.0 * math.pi / wavelength
    n = ns * (nb + 1)
    xi = vec[:n].reshape(ns, nb + 1)
    eta = vec[n:2 * n].reshape(ns, nb + 1)
    amp = np.sqrt(np.abs(xi) ** 2 + np.abs(eta) ** 2)
    amp /= amp.max()
    s = wavelength * np.arange(ns) / ns
    b = vertical(nb, depth, beta, order)[0]
    # crest: where the base surface Y(s, b = 0) is highest (s on a fine grid)
    fac = 32
    sf = wavelength * np.arange(ns * fac) / (ns * fac)
    s_crest = sf[np.argmax(base_xy(sf, np.array([0.0]), steepness, k)[1][:, 0])]
    # decay in b: e-folding depth of max_s amp from a least-squares line through log amp vs b,
    # from the surface down to the first node where it falls below fit_floor of its maximum
    # (log amp interpolated linearly onto equispaced b, so that the stretched grid's crowding
    # at the surface does not weight the fit)
    prof = amp.max(axis=0)
    below = np.flatnonzero(prof[::-1] < fit_floor * prof.max())
    top = nb + 1 - (below[0] if len(below) else nb + 1)
    bu = np.linspace(b[top], 0.0, 501)
    slope = np.polyfit(bu, np.interp(bu, b[top:], np.log(prof[top:])), 1)[0]
    # 1/e depth read off directly (first crossing below the surface value / e)
    sub = np.flatnonzero(prof[::-1] < prof[-1] / math.e)
    if len(sub):
        j = nb - sub[0]  # first node below the crossing; interpolate log prof in b
        la, lb = np.log(prof[j]), np.log(prof[j + 1])
        d_direct = -(b[j + 1] + (np.log(prof[-1]) - 1.0 - lb) * (b[j] - b[j + 1]) / (la - lb))
    else:
        d_direct = float("nan")
    # along the surface row, on a fine periodic interpolant of xi and eta
    row = np.sqrt(np.abs(fourier_refine(xi[:, nb:], fac)[:, 0]) ** 2
                  + np.abs(fourier_refine(eta[:, nb:], fac)[:, 0]) ** 2)
    imax = int(np.argmax(row))
    rel = (sf[imax] - s_crest + 0.5 * wavelength) % wavelength - 0.5 * wavelength
    x_rel = (base_xy(np.array([s_crest + rel]), np.array([0.0]), steepness, k)[0][0, 0]
             - base_xy(np.array([s_crest]), np.array([0.0]), steepness, k)[0][0, 0])
    r = np.roll(row, len(row) // 2 - imax) / row[imax]
    c0 = len(r) // 2
    lo = np.flatnonzero(r[:c0] < 0.5)
    hi = np.flatnonzero(r[c0:] < 0.5)
    if len(lo) and len(hi):
        i0, i1 = lo[-1], c0 + hi[0]
        x0 = i0 + (0.5 - r[i0]) / (r[i0 + 1] - r[i0])
        x1 = i1 - 1 + (r[i1 - 1] - 0.5) / (r[i1 - 1] - r[i1])
        fwhm = (x1 - x0) * wavelength / len(r)
    else:
        fwhm = float("nan")  # never below half: wider than the wavelength
    jmax = np.unravel_index(np.argmax(amp), amp.shape)
    return {"s": s, "b": b, "amp": amp, "s_crest": s_crest,
            "decay_fit": 1.0 / slope if slope > 0 else float("inf"),
            "fit_range": (b[top], 0.0), "decay_direct": d_direct,
            "fwhm": fwhm, "fwhm_frac": fwhm / wavelength, "smax_rel": rel, "xmax_rel": x_rel,
            "global_max": (s[jmax[0]], b[jmax[1]])}


def mode_figure(path, cases, depth_shown=0.25, wavelength=1.0, floor=1e-3):
    """One row per case: amplitude over (s, b), and over the base wave's (X, Y) at t = 0.

    Colours are log10 of the normalised amplitude, from log10(floor) to 0: the modes of the steep
    waves are surface layers a few mm thick in b, invisible on a linear scale over 0.25 m.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = 2.0 * math.pi / wavelength
    fig, axes = plt.subplots(len(cases), 2, figsize=(15, 3.4 * len(cases)), squeeze=False,
                             gridspec_kw={"width_ratios": [1, 1.7]})
    lo = math.log10(floor)
    levels = np.linspace(lo, 0.0, 25)
    ticks = np.arange(math.ceil(lo), 0.5, 0.5)
    cblabel = "log10(|q| / max |q|)"
    for (ka, grid, lam, sh), (axl, axr) in zip(cases, axes):
        s, b, amp = sh["s"], sh["b"], sh["amp"]
        jb = np.flatnonzero(b >= -depth_shown - 1e-12)
        jb = np.concatenate([[jb[0] - 1], jb]) if jb[0] > 0 else jb  # reach below -depth_shown
        # close the period: repeat s = 0 at s = L
        s_closed = np.concatenate([s, [wavelength]])
        ap_ = np.log10(np.maximum(np.vstack([amp, amp[:1]])[:, jb], floor))
        cs = axl.contourf(s_closed, b[jb], ap_.T, levels=levels, cmap="viridis")
        for sx in (sh["s_crest"], sh["s_crest"] + wavelength):  # the crest, and its period
            axl.axvline(sx, color="r", ls="--", lw=2.0, clip_on=False,
                        label="crest label" if sx == sh["s_crest"] else None)
        axl.axvline((sh["s_crest"] + 0.5 * wavelength) % wavelength, color="w", ls=":", lw=1.2,
                    label="trough label")
        axl.set_xlim(0.0, wavelength)
        axl.set_ylim(-depth_shown, 0.0)
        axl.set_xlabel("s = a - c t  [m]")
        axl.set_ylabel("b  [m]")
        axl.set_title(f"kA = {ka:.2f}: Re(lambda) = {lam.real:.4f} 1/s, grid {grid} (labels)",
                      fontsize=10)
        axl.legend(loc="lower right", fontsize=8, framealpha=0.6)
        fig.colorbar(cs, ax=axl, label=cblabel, ticks=ticks)
        # physical positions at t = 0, one period centred on the crest
        shift = np.floor((s - sh["s_crest"]) / wavelength + 0.5) * wavelength
        order = np.argsort(s - shift)
        sc = np.concatenate([(s - shift)[order], [(s - shift)[order][0] + wavelength]])
        ac = np.log10(np.maximum(np.vstack([amp[order], amp[order][:1]])[:, jb], floor))
        X, Y = base_xy(sc, b[jb], ka, k)
        cs2 = axr.contourf(X, Y, ac, levels=levels, cmap="viridis")
        sf = np.linspace(sc[0], sc[-1], 801)
        Xs, Ys = base_xy(sf, np.array([0.0]), ka, k)
        axr.plot(Xs[:, 0], Ys[:, 0], "k-", lw=1.2, label="free surface")
        xc, yc = base_xy(np.array([sh["s_crest"]]), np.array([0.0]), ka, k)
        axr.plot(xc[0], yc[0], "rv", ms=6, label="crest")
        axr.set_aspect("equal")
        axr.set_ylim(base_xy(sc, np.array([-depth_shown]), ka, k)[1].max(), Ys.max() + 0.02)
        axr.set_xlim(X.min(), X.max())
        axr.set_xlabel("X  [m]  (t = 0)")
        axr.set_ylabel("Y  [m]")
        axr.set_title(f"kA = {ka:.2f}: the same on the base wave's positions, labels"
                      f" b >= -{depth_shown} m", fontsize=10)
        axr.legend(loc="lower right", fontsize=8, framealpha=0.6)
        fig.colorbar(cs2, ax=axr, label=cblabel, ticks=ticks)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steepness", type=float, nargs="+", default=[0.7, 0.8, 0.9])
    ap.add_argument("--grids", nargs="+", default=["32x32", "48x48"], help="NSxNB")
    ap.add_argument("--order", type=int, default=6, help="finite-difference order (even)")
    ap.add_argument("--rows", nargs="+", default=["midpoints"], choices=["midpoints", "nodes"])
    ap.add_argument("--beta", type=float, default=5.0, help="stretching toward the surface")
    ap.add_argument("--depth", type=float, default=1.0, help="depth, in wavelengths")
    ap.add_argument("--coarse", default="16x12", help="dense grid that supplies the shifts")
    ap.add_argument("--shifts", type=float, nargs="*", default=[0.5, 1, 2, 4, 8, 16, 32],
                    help="real shifts searched besides the coarse grid's leading rates")
    ap.add_argument("--nshift", type=int, default=3, help="coarse leading modes used as shifts")
    ap.add_argument("--nev", type=int, default=16, help="eigenvalues per shift")
    ap.add_argument("--dense-max", type=int, default=3000, help="largest dense pencil")
    ap.add_argument("--top", type=int, default=3, help="eigenvalues listed per case")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--mode-figure", metavar="FILE",
                    help="draw the leading kept eigenvector of each steepness (PNG) and print "
                         "its decay depth, width and position")
    args = ap.parse_args()
    if args.order % 2 or args.order < 2:
        sys.exit("gerstner_stability_fd: --order must be even and >= 2")

    results = []
    figure_cases = {}
    for ka in args.steepness:
        if not 0.0 <= ka < 1.0:
            sys.exit(f"gerstner_stability_fd: steepness {ka} outside [0, 1)")
        for rows in args.rows:
            cns, cnb = (int(v) for v in args.coarse.lower().split("x"))
            cmodes, omega, _, _ = leading(ka, cns, cnb, args.order, rows, args.beta, args.depth,
                                          [], 10**9, args.nev)
            smooth = [m for m in cmodes if m[3] and m[0].real > 1e-6]
            shifts = sorted({round(m[0].real, 6) for m in smooth[:args.nshift]}
                            | set(args.shifts)) or [1.0]
            print(f"kA {ka:.2f} {rows}: coarse {args.coarse} leading "
                  + ", ".join(f"{m[0].real:+.4f}{m[0].imag:+.3f}i" for m in smooth[:3])
                  + f"; shifts {shifts}", flush=True)
            for grid in args.grids:
                ns, nb = (int(v) for v in grid.lower().split("x"))
                t0 = time.time()
                modes, omega, method, n = leading(ka, ns, nb, args.order, rows, args.beta,
                                                  args.depth, shifts, args.dense_max, args.nev)
                good = [m for m in modes if m[3]]
                bad = [m for m in modes if not m[3]]
                lead = good[0] if good else None
                raw = modes[0] if modes else None
                res = {"steepness": ka, "ns": ns, "nb": nb, "order": args.order, "rows": rows,
                       "beta": args.beta, "depth": args.depth, "omega": omega,
                       "method": method, "unknowns": n, "shifts": shifts,
                       "growth_rate": lead[0].real if lead else None,
                       "imag": lead[0].imag if lead else None,
                       "leading": [[m[0].real, m[0].imag, m[1], m[2]] for m in good[:args.top]],
                       "leading_unfiltered": [raw[0].real, raw[0].imag, raw[1], raw[2]]
                       if raw else None,
                       "rejected_above": [[m[0].real, m[0].imag, m[1], m[2]] for m in bad
                                          if lead is None or m[0].real > lead[0].real][:5],
                       "seconds": time.time() - t0}
                results.append(res)
                listed = ", ".join(f"{m[0].real:+.4f}{m[0].imag:+.3f}i" for m in good[:args.top])
                msg = (f"kA {ka:.2f}  {ns:3d} x {nb:<3d} p{args.order} {rows:9s} {method:5s}"
                       f" max Re(lambda) = {lead[0].real:9.4f} 1/s (Im {lead[0].imag:+.4f},"
                       f" fs {lead[1]:.1e}, fb {lead[2]:.1e})  leading: {listed}"
                       if lead else f"kA {ka:.2f}  {ns} x {nb}: no smooth mode found")
                if res["rejected_above"]:
                    msg += f"  [{len(res['rejected_above'])} grid-scale mode(s) above, max " \
                           f"{res['rejected_above'][0][0]:+.4f}]"
                print(msg + f"  ({res['seconds']:.0f} s)", flush=True)
                if args.mode_figure and lead is not None and rows == args.rows[0]:
                    figure_cases[ka] = (ka, f"{ns}x{nb}", lead[0],
                                        mode_shape(lead[4], ns, nb, ka, args.depth, args.beta,
                                                   args.order))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=1)
    if args.mode_figure:
        if not figure_cases:
            sys.exit("gerstner_stability_fd: no kept mode to draw")
        for ka, grid, lam, sh in figure_cases.values():
            print(f"mode kA {ka:.2f} {grid}: Re(lambda) = {lam.real:.4f} 1/s; decay depth in b"
                  f" {sh['decay_fit'] * 1e3:.1f} mm (fit of log max_s|q| over b in"
                  f" [{sh['fit_range'][0]:.3f}, 0]; 1/e depth read directly"
                  f" {sh['decay_direct'] * 1e3:.1f} mm); surface FWHM in s {sh['fwhm']:.4f} m"
                  f" = {sh['fwhm_frac']:.3f} L; max at s - s_crest = {sh['smax_rel']:+.4f} m"
                  f" (X - X_crest = {sh['xmax_rel']:+.4f} m at t = 0)"
                  f" (global max at s = {sh['global_max'][0]:.3f}, b = {sh['global_max'][1]:.4f})")
        mode_figure(args.mode_figure, list(figure_cases.values()))
        print(f"mode figure: {args.mode_figure}")


if __name__ == "__main__":
    main()
