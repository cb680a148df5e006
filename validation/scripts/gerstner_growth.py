#!/usr/bin/env python3
"""The vorticity scheme's own growth rate of Gerstner's wave's 2D instability, against label
resolution and time step (issue 24).

Two measurements on runs of `gerstner-deep` at steepness kA with the grid-scale stop lifted, both
from the position error against the exact wave (monitor.csv, every 2 ms):

- `fit`: one run; the slope of log(error) over its rise from 1e-3 A to 2e-2 A, as the CTest
  lagrangian.linear_stability measures it. The seed is the step's own error, which projects on
  every mode: the slope is still in a transient when the rise turns nonlinear, and on fine grids
  it overestimates the leading rate by several per cent.
- `renormalised` (default): the power method on the scheme itself. The run goes into the linear
  regime, then, segment after segment, the departure from the exact wave is scaled back to `amp`
  A and the run continued from its edited checkpoint (`parallax run --restart`): positions at t and
  at t - dt (the scheme's state is the two position levels; the step velocity follows) so that the
  scheme continues the same departure, smaller. The fastest mode takes over within a few segments;
  the rate of the last segments is the discrete leading eigenvalue of the scheme on its grid, to
  be compared with the eigenvalue analysis on the same grid (gerstner_stability.py) and, refined,
  with the converged rate.

The checkpoint edit rewrites the header's CRC-32 (core/checkpoint.cpp) so that the run accepts it.
Needs h5py (Debian: python3-h5py).

usage: gerstner_growth.py PARALLAX WORK [--steepness 0.9] [--grids 25x24 33x48] [--dt 1.25e-4]
                          [--method renormalised|fit] [--start S] [--segment S] [--segments N]
                          [--amp A] [--json FILE]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import zlib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "validation", "cases", "gerstner-deep.yaml")
HEADER = 512  # the checkpoint's user block (core/checkpoint.cpp)


def analysis_rates(g=9.81):
    """The linear stability analysis' growth rate (1/s) by steepness, for this scene's wave (1 m,
    one wavelength deep), from validation/reference/gerstner_linear_stability_2d.csv."""
    omega = math.sqrt(g * 2 * math.pi)
    with open(os.path.join(ROOT, "validation", "reference",
                           "gerstner_linear_stability_2d.csv")) as fh:
        rows = csv.DictReader(line for line in fh if not line.startswith("#"))
        return {round(float(r["steepness"]), 6): float(r["rate_over_omega"]) * omega
                for r in rows}


def run_args(parallax, ka, na, nb, dt, periods):
    return [parallax, "run", SCENE, "--solver", "lagrangian", "-q", "--no-fields",
            "--set", f"initial.gerstner.steepness={ka}",
            "--set", f"solvers.lagrangian.levels.0.cells=[{na},{nb}]",
            "--set", f"solvers.lagrangian.levels.0.dt={dt}",
            "--set", "solvers.lagrangian.grid_scale_limit=1", "--set", "monitor.interval=0.002",
            "--set", f"time.periods={periods}"]


def record(out):
    with open(os.path.join(out, "monitor.csv")) as fh:
        table = list(csv.DictReader(fh))
    return (np.array([float(r["t"]) for r in table]),
            np.array([float(r["position_error"]) for r in table]))


def fit_rate(parallax, work, ka, na, nb, dt, periods):
    out = os.path.join(work, f"fit-ka{ka}-{na}x{nb}-dt{dt}")
    run = subprocess.run(run_args(parallax, ka, na, nb, dt, periods) + ["--force", "-o", out],
                         capture_output=True, text=True)
    t, err = record(out)
    above0, above1 = err > 1e-3, err > 2e-2
    if not above0.any() or not above1.any():
        return math.nan, f"no rise through [1e-3, 2e-2] A (exit {run.returncode})"
    i0, i1 = int(np.argmax(above0)), int(np.argmax(above1))
    if i1 - i0 < 10:
        return math.nan, f"rise too short ({i1 - i0} samples)"
    rate = np.polyfit(t[i0:i1], np.log(err[i0:i1]), 1)[0]
    return rate, f"t = {t[i0]:.3f} to {t[i1]:.3f} s"


def seal(path):
    """The checkpoint header: magic, length and the CRC-32 of the bytes after the header."""
    with open(path, "rb") as fh:
        data = fh.read()
    head = b"PARALLAX CHECKPOINT\nbytes %d\ncrc32 %08x\n" % (
        len(data), zlib.crc32(data[HEADER:]) & 0xFFFFFFFF)
    with open(path, "r+b") as fh:
        fh.write(head + b"\0" * (HEADER - len(head)))


class Wave:
    """Gerstner's displacements at the vorticity scheme's nodes: a_j = j / na (Fourier), b on the
    Chebyshev-Lobatto nodes of [-1, 0] (wavelength and depth 1 m), node index j (nb + 1) + row."""

    def __init__(self, ka, na, nb, g=9.81):
        self.k = 2 * math.pi
        self.amp = ka / self.k
        self.omega = math.sqrt(g * self.k)
        a = np.arange(na) / na
        b = 0.5 * (-np.cos(np.pi * np.arange(nb + 1) / nb) - 1.0)
        aa, bb = np.meshgrid(a, b, indexing="ij")
        self.a, self.r = aa.ravel(), self.amp * np.exp(self.k * bb.ravel())

    def displacement(self, t):
        th = self.k * self.a - self.omega * t
        return -self.r * np.sin(th), self.r * np.cos(th)


def rescale(checkpoint, wave, amp):
    """Scales the departure from the exact wave at t and at t - dt to `amp` A; returns t."""
    import h5py
    with h5py.File(checkpoint, "r+") as f:
        g = f["lagrangian/spectral"]
        t, dt = float(f["lagrangian/time"][()]), float(f["lagrangian/dt_prev"][()])
        x, y, vx, vy = (g[n][:] for n in ("x", "y", "vx", "vy"))
        if x.size != wave.a.size:
            sys.exit(f"{checkpoint}: {x.size} nodes, not the {wave.a.size} of the grid asked for")
        ex, ey = wave.displacement(t)
        px, py = wave.displacement(t - dt)
        dx, dy = x - ex, y - ey
        dxp, dyp = (x - dt * vx) - px, (y - dt * vy) - py
        scale = amp * wave.amp / np.sqrt(dx ** 2 + dy ** 2).max()
        nx, ny = ex + scale * dx, ey + scale * dy
        g["x"][:], g["y"][:] = nx, ny
        g["vx"][:] = (nx - (px + scale * dxp)) / dt
        g["vy"][:] = (ny - (py + scale * dyp)) / dt
    seal(checkpoint)
    return t


def renormalised_rate(parallax, work, ka, na, nb, dt, start, segment, segments, amp):
    out = os.path.join(work, f"renorm-ka{ka}-{na}x{nb}-dt{dt}")
    wave = Wave(ka, na, nb)
    step = int(round(start / dt))
    per = int(round(segment / dt))
    periods = (start + segment * (segments + 1)) * wave.omega / (2 * math.pi)
    subprocess.run(run_args(parallax, ka, na, nb, dt, periods) +
                   ["--force", "-o", out, "--stop-after-steps", str(step)],
                   check=True, capture_output=True)
    rates = []
    for _ in range(segments):
        t0 = rescale(os.path.join(out, "checkpoint.h5"), wave, amp)
        step += per
        run = subprocess.run([parallax, "run", "--restart", out, "-q", "--no-fields",
                              "--stop-after-steps", str(step)], capture_output=True, text=True)
        if run.returncode != 0:
            return rates, f"restart exit {run.returncode}: {run.stdout[-300:]}"
        t, err = record(out)
        # The segment's second half: past the restart, where the fastest mode leads.
        t1 = t.max()
        sel = (t > 0.5 * (t0 + t1)) & (t <= t1)
        rates.append(float(np.polyfit(t[sel], np.log(err[sel]), 1)[0]))
    return rates, f"segments of {segment:g} s from t = {start:g} s, rescaled to {amp:g} A"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("parallax")
    ap.add_argument("work")
    ap.add_argument("--steepness", type=float, nargs="+", default=[0.9])
    ap.add_argument("--grids", nargs="+", default=["25x24", "33x48"])
    ap.add_argument("--dt", type=float, nargs="+", default=[1.25e-4])
    ap.add_argument("--method", choices=["renormalised", "fit"], default="renormalised")
    ap.add_argument("--periods", type=float, default=10, help="fit: run length (wave periods)")
    ap.add_argument("--start", type=float, help="renormalised: first segment's start (s); "
                    "default 8 e-folds of the analysis' rate, into the linear regime")
    ap.add_argument("--segment", type=float, help="renormalised: segment length (s); default "
                    "2.4 e-folds of the analysis' rate")
    ap.add_argument("--segments", type=int, default=6)
    ap.add_argument("--amp", type=float, default=1e-5, help="departure rescaled to this (in A)")
    ap.add_argument("--json")
    a = ap.parse_args()
    analysis = analysis_rates()
    os.makedirs(a.work, exist_ok=True)
    results = []
    for ka in a.steepness:
        for g in a.grids:
            na, nb = (int(v) for v in g.split("x"))
            for dt in a.dt:
                if a.method == "fit":
                    rate, how = fit_rate(a.parallax, a.work, ka, na, nb, dt, a.periods)
                    rates = [rate]
                else:
                    lam = analysis.get(round(ka, 6))
                    if lam is None and (a.start is None or a.segment is None):
                        sys.exit(f"kA {ka}: give --start and --segment (no analysis rate here)")
                    start = a.start if a.start is not None else 8.0 / lam
                    segment = a.segment if a.segment is not None else 2.4 / lam
                    rates, how = renormalised_rate(a.parallax, a.work, ka, na, nb, dt, start,
                                                   segment, a.segments, a.amp)
                    rate = rates[-1] if len(rates) == a.segments else math.nan
                segs = " ".join(f"{r:.4f}" for r in rates)
                print(f"kA {ka:.2f}  {na:3d} x {nb:3d}  dt {dt:.3e}  rate {rate:8.4f} 1/s  "
                      f"({how}; segments {segs})", flush=True)
                results.append({"steepness": ka, "na": na, "nb": nb, "dt": dt, "rate": rate,
                                "method": a.method, "segments": rates})
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(results, fh, indent=1)
    if any(not math.isfinite(r["rate"]) for r in results):
        sys.exit("some runs gave no rate")


if __name__ == "__main__":
    main()
