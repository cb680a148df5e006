#!/usr/bin/env python3
"""Overlay kinetic-energy spectra E(k) of Parallax runs (spectrum.csv + summary.json in each run).

usage: spectra_figure.py OUT_PNG [--file NAME] [--reference RUN_DIR [--cost CSV]] RUN_DIR...

--file: the spectrum file in each run directory (default spectrum.csv, the final state's;
spectrum_t<T>.csv for the spectrum taken at t = T).

With --reference, a second panel shows each run's E(k) / E_ref(k), shell by shell, with the bands
1.2 and 2 either way (the Eulerian bound of spectrum_error and SPH's departure). With --cost (the
report's <scene>_spectra.csv: solver, level, wall_seconds, spectrum_error), a third panel shows each
run's spectrum_error against its wall time: the speed/accuracy trade on the spectrum.
"""
import csv
import json
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"exact": "black", "spectral": "black", "eulerian": "tab:blue", "lagrangian": "tab:green",
           "sph": "tab:red"}
LINESTYLES = ["-", "--", ":", "-."]


FILE = "spectrum.csv"


def read(run):
    """k, E, the run's summary, and the spectrum's time (from its header)."""
    with open(os.path.join(run, FILE)) as f:
        lines = f.readlines()
    rows = [r for r in csv.reader(line for line in lines if not line.startswith("#"))][1:]
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    time = summary["time"]
    for line in lines:
        if line.startswith("# kinetic-energy spectrum at t = "):
            time = float(line.split("t = ")[1].split()[0])
    return [float(r[0]) for r in rows], [float(r[1]) for r in rows], dict(summary, time=time)


def draw_cost(ax, csv_file, reference):
    with open(csv_file) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(reference, "summary.json")) as f:
        ref = json.load(f)
    by_solver = {}
    for r in rows:
        e, w = float(r["spectrum_error"]), float(r["wall_seconds"])
        if e == e and e > 0 and w > 0:  # NaN-safe: a missing error is not drawn
            by_solver.setdefault(r["solver"], []).append((w, e, r["level"]))
    for solver, pts in sorted(by_solver.items()):
        pts.sort()
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", color=COLOURS.get(solver),
                  label=solver)
        for w, e, level in pts:
            ax.annotate(f"L{level}", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.axhline(math.log(1.2), color="grey", linestyle=":", linewidth=0.8)
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("spectrum_error = max |log E/E_ref| up to a third of the cut-off")
    ax.set_title(f"spectrum error against cost (reference {ref['solver']} L{ref['level']}, "
                 f"{ref['wall_seconds']:.3g} s)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def main():
    global FILE
    args = sys.argv[1:]
    out, reference = args[0], None
    runs = args[1:]
    if len(runs) >= 2 and runs[0] == "--file":
        FILE, runs = runs[1], runs[2:]
    cost = None
    if len(runs) >= 2 and runs[0] == "--reference":
        reference, runs = runs[1], runs[2:]
    if len(runs) >= 2 and runs[0] == "--cost":
        cost, runs = runs[1], runs[2:]
    if reference:
        fig = plt.figure(figsize=(13 if cost else 7, 7.5))
        grid = fig.add_gridspec(2, 2 if cost else 1, height_ratios=[2, 1])
        ax = fig.add_subplot(grid[0, 0])
        rx = fig.add_subplot(grid[1, 0], sharex=ax)
        if cost:
            draw_cost(fig.add_subplot(grid[:, 1]), cost, reference)
        kr, er, _ = read(reference)
        # Shells of round-off only (below 1e-12 of the fullest: modes the flow's symmetry keeps
        # empty) have no ratio to draw, as compare_spectra leaves them out.
        floor = 1e-12 * max(er)
        ref = {round(k, 9): e for k, e in zip(kr, er) if e > floor}
    else:
        fig, ax = plt.subplots(figsize=(7, 5))
        rx, ref = None, {}
    anchor = None
    seen = {}
    peak = 0.0
    for run in runs:
        k, e, s = read(run)
        pts = [(a, b) for a, b in zip(k, e) if b > 0]
        if not pts:
            continue
        peak = max(peak, max(p[1] for p in pts))
        n = seen.get(s["solver"], 0)
        seen[s["solver"]] = n + 1
        style = dict(color=COLOURS.get(s["solver"]), linestyle=LINESTYLES[n % len(LINESTYLES)])
        if s["solver"] == "exact":
            style = dict(color="black", linestyle="--")
        res = s.get("resolution", {})
        cells = "x".join(str(c) for c in res.get("cells", [])) or \
            (f"{res['particles']} particles" if res.get("particles") else f"level {s['level']}")
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], linewidth=1.2 if run == reference else 1.0,
                  label=f"{s['solver']} {cells} ({s['scene']}, t = {s['time']:.3g} s)", **style)
        if rx is not None and run != reference:
            ratio = [(a, b / ref[round(a, 9)]) for a, b in pts if round(a, 9) in ref]
            rx.semilogx([p[0] for p in ratio], [p[1] for p in ratio], **style)
        if anchor is None:
            # The guides start from the first shell that holds a thousandth of the run's fullest.
            top = max(p[1] for p in pts)
            anchor = next(p for p in pts if p[1] >= 1e-3 * top)
    if anchor:
        k0, e0 = anchor
        ks = [k0 * 2 ** i for i in range(6)]
        ax.loglog(ks, [e0 * (x / k0) ** -3 for x in ks], ":", color="grey", label="k^-3")
        ax.loglog(ks, [e0 * (x / k0) ** (-5 / 3) for x in ks], "-.", color="grey", label="k^-5/3")
    if peak > 0:
        ax.set_ylim(bottom=peak * 1e-12)  # below: the round-off floor of the dealiased modes
    ax.set_ylabel("E(k) (m^2/s^2 per shell)")
    ax.set_title("kinetic-energy spectra" + (" against the reference" if reference else " on a common grid"))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    if rx is not None:
        for level, style in ((1.2, ":"), (2.0, "--")):
            rx.axhline(level, color="grey", linestyle=style, linewidth=0.8)
            rx.axhline(1.0 / level, color="grey", linestyle=style, linewidth=0.8)
        rx.axhline(1.0, color="black", linewidth=0.8)
        rx.set_yscale("log")
        rx.set_ylim(0.1, 10.0)
        rx.set_ylabel("E / E_ref")
        rx.set_xlabel("k (rad/m)")
        rx.grid(True, which="both", alpha=0.3)
    else:
        ax.set_xlabel("k (rad/m)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"figure: {out}")


if __name__ == "__main__":
    main()
