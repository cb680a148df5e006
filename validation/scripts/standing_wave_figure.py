#!/usr/bin/env python3
"""A viscous standing wave: every run's surface amplitude against Prosperetti's solution.

usage: standing_wave_figure.py OUT_PNG RUN_DIR...

Each RUN_DIR holds monitor.csv with t, surface_amplitude (a / a0, the cos(kx) mode of the
liquid's height) and surface_amplitude_reference (Prosperetti's a(t) / a0), and summary.json.
Panel 1: a(t) / a0 of every run over the reference. Panel 2: |a - a_ref| / a0 against t (log).
"""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    fig, (ax, ex) = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True,
                                 gridspec_kw={"height_ratios": [2, 1]})
    reference = None
    for n, run in enumerate(runs):
        rows = read_csv(os.path.join(run, "monitor.csv"))
        if not rows or "surface_amplitude" not in rows[0]:
            continue
        with open(os.path.join(run, "summary.json")) as f:
            s = json.load(f)
        cells = "x".join(str(c) for c in s.get("resolution", {}).get("cells", []))
        t = [float(r["t"]) for r in rows]
        a = [float(r["surface_amplitude"]) for r in rows]
        colour = COLOURS[n % len(COLOURS)]
        label = f"{s.get('solver', '?')} {cells}"
        ax.plot(t, a, color=colour, linewidth=1.2, label=label)
        if "surface_amplitude_reference" in rows[0]:
            ref = [float(r["surface_amplitude_reference"]) for r in rows]
            if reference is None:
                reference = (t, ref)
            ex.semilogy(t, [max(abs(x - y), 1e-8) for x, y in zip(a, ref)], color=colour,
                        linewidth=1.0, label=label)
    if reference is not None:
        ax.plot(reference[0], reference[1], color="black", linewidth=2.5, alpha=0.35,
                label="Prosperetti (1981)")
    ax.set_ylabel("a(t) / a0")
    ax.axhline(0.0, color="grey", linewidth=0.5)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Viscous standing wave: the surface's cos(kx) mode")
    ex.set_xlabel("t (s)")
    ex.set_ylabel("|a - a_ref| / a0")
    ex.axhline(0.01, color="grey", linestyle="--", linewidth=0.8)
    ex.text(0.0, 0.011, "1 % of a0", fontsize=7, color="grey")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
