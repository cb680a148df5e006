#!/usr/bin/env python3
"""The vorticity scheme's own growth rate of Gerstner's wave's 2D instability, against label
resolution and time step (issue 24): each run of `gerstner-deep` at steepness kA, with the grid-scale
stop lifted, records its position error against the exact wave every 2 ms; the rate is the slope of
log(error) over its exponential rise from 1e-3 A (past the time error) to 2e-2 A (before it turns
nonlinear), as the CTest lagrangian.linear_stability measures it on one grid.

usage: gerstner_growth.py PARALLAX WORK [--steepness 0.7 0.8 0.9] [--grids 17x16 25x24 33x32]
                          [--dt 0.001 0.0005] [--periods 10] [--json FILE]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def growth(parallax, work, ka, na, nb, dt, periods):
    out = os.path.join(work, f"ka{ka}-{na}x{nb}-dt{dt}")
    scene = os.path.join(ROOT, "validation", "cases", "gerstner-deep.yaml")
    args = [parallax, "run", scene, "--solver", "lagrangian", "-q", "--no-fields", "--force",
            "-o", out, "--set", f"initial.gerstner.steepness={ka}",
            "--set", f"solvers.lagrangian.levels.0.cells=[{na},{nb}]",
            "--set", f"solvers.lagrangian.levels.0.dt={dt}",
            "--set", "solvers.lagrangian.grid_scale_limit=1", "--set", "monitor.interval=0.002",
            "--set", f"time.periods={periods}"]
    run = subprocess.run(args, capture_output=True, text=True)
    with open(os.path.join(out, "monitor.csv")) as fh:
        table = list(csv.DictReader(fh))
    t = np.array([float(r["t"]) for r in table])
    err = np.array([float(r["position_error"]) for r in table])
    above0, above1 = err > 1e-3, err > 2e-2
    if not above0.any() or not above1.any():
        return math.nan, f"no rise through [1e-3, 2e-2] A (exit {run.returncode})"
    i0, i1 = int(np.argmax(above0)), int(np.argmax(above1))
    if i1 - i0 < 10:
        return math.nan, f"rise too short ({i1 - i0} samples)"
    rate = np.polyfit(t[i0:i1], np.log(err[i0:i1]), 1)[0]
    return rate, f"t = {t[i0]:.3f} to {t[i1]:.3f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("parallax")
    ap.add_argument("work")
    ap.add_argument("--steepness", type=float, nargs="+", default=[0.7, 0.8, 0.9])
    ap.add_argument("--grids", nargs="+", default=["17x16", "25x24", "33x32"])
    ap.add_argument("--dt", type=float, nargs="+", default=[0.001, 0.0005])
    ap.add_argument("--periods", type=float, default=10, help="run length (wave periods)")
    ap.add_argument("--json")
    a = ap.parse_args()
    results = []
    for ka in a.steepness:
        for g in a.grids:
            na, nb = (int(v) for v in g.split("x"))
            for dt in a.dt:
                rate, how = growth(a.parallax, a.work, ka, na, nb, dt, a.periods)
                print(f"kA {ka:.2f}  {na:3d} x {nb:3d}  dt {dt:.5f}  rate {rate:8.4f} 1/s  ({how})",
                      flush=True)
                results.append({"steepness": ka, "na": na, "nb": nb, "dt": dt, "rate": rate})
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(results, fh, indent=1)
    if any(not math.isfinite(r["rate"]) for r in results):
        sys.exit("some runs gave no rate")


if __name__ == "__main__":
    main()
