#!/usr/bin/env python3
"""The 3D Taylor-Green vortex at Re = 1600: every run's dissipation rate over the DNS's.

usage: dissipation_figure.py OUT_PNG DNS_CSV VOLUME_TIMES_DENSITY NU RUN_DIR...

Each RUN_DIR holds monitor.csv (t, kinetic_energy and, where the solver monitors it, enstrophy) and
summary.json. Panel 1: -dE/dt of the energy per unit volume (three-point differences, as
validation/dissipation.cpp takes them) against the DNS. Panel 2: the scheme's own share of the
decay, (-dE/dt - 2 nu Z) / DNS peak, for the runs that monitor Z. Panel 3: the error of the
dissipation peak against wall time (summary.json's dissipation_peak_error), the speed/accuracy trade.
"""
import csv
import json
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"spectral": "black", "eulerian": "tab:blue", "sph": "tab:red", "lagrangian": "tab:green"}
LINESTYLES = ["-", "--", ":", "-."]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def rate(t, x):
    """-dx/dt at the interior samples (three-point formula on uneven times)."""
    out_t, out = [], []
    for i in range(1, len(t) - 1):
        h1, h2 = t[i] - t[i - 1], t[i + 1] - t[i]
        if h1 <= 0 or h2 <= 0:
            continue
        d = (h1 * h1 * x[i + 1] - h2 * h2 * x[i - 1] + (h2 * h2 - h1 * h1) * x[i]) / (h1 * h2 * (h1 + h2))
        out_t.append(t[i])
        out.append(-d)
    return out_t, out


def main():
    out, dns_file, volume, nu = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    runs = sys.argv[5:]
    dns = read_csv(dns_file)
    td = [float(r["t"]) for r in dns]
    ed = [float(r["dissipation_rate"]) for r in dns]
    peak = max(ed)
    fig = plt.figure(figsize=(14, 6.5))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.6, 1], height_ratios=[2, 1])
    ax = fig.add_subplot(grid[0, 0])
    nx = fig.add_subplot(grid[1, 0], sharex=ax)
    cx = fig.add_subplot(grid[:, 1])
    ax.plot(td, ed, color="grey", linewidth=3, alpha=0.5, label="DNS 512^3 (spectral)")
    seen, cost = {}, {}
    for run in runs:
        with open(os.path.join(run, "summary.json")) as f:
            s = json.load(f)
        rows = read_csv(os.path.join(run, "monitor.csv"))
        if not rows:
            continue
        t = [float(r["t"]) for r in rows]
        e = [float(r["kinetic_energy"]) / volume for r in rows]
        rt, rv = rate(t, e)
        n = seen.get(s["solver"], 0)
        seen[s["solver"]] = n + 1
        style = dict(color=COLOURS.get(s["solver"]), linestyle=LINESTYLES[n % len(LINESTYLES)])
        res = s.get("resolution", {})
        cells = "x".join(str(c) for c in res.get("cells", [])) or \
            (f"{res['particles']} particles" if res.get("particles") else f"level {s['level']}")
        label = f"{s['solver']} {cells} ({s['wall_seconds']:.3g} s)"
        ax.plot(rt, rv, linewidth=1.0, label=label, **style)
        if "enstrophy" in rows[0]:
            z = {float(r["t"]): float(r["enstrophy"]) for r in rows}
            share = [(a, (b - 2 * nu * z[a]) / peak) for a, b in zip(rt, rv) if a in z]
            nx.plot([p[0] for p in share], [p[1] for p in share], linewidth=1.0, **style)
        err = s.get("metrics", {}).get("dissipation_peak_error")
        if err is not None and err == err and err > 0 and s["wall_seconds"] > 0:
            cost.setdefault(s["solver"], []).append((s["wall_seconds"], err, cells))
    ax.set_ylabel("-dE/dt")
    ax.set_title("Taylor-Green vortex, Re = 1600: dissipation rate against the DNS "
                 f"(peak {peak:.5f})", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    nx.axhline(0.0, color="black", linewidth=0.8)
    nx.set_ylabel("(-dE/dt - 2 nu Z) / DNS peak")
    nx.set_xlabel("t")
    nx.grid(True, alpha=0.3)
    for solver, pts in sorted(cost.items()):
        pts.sort()
        cx.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", color=COLOURS.get(solver), label=solver)
        for w, err, cells in pts:
            cx.annotate(cells, (w, err), textcoords="offset points", xytext=(4, 4), fontsize=7)
    cx.axhline(0.05, color="grey", linestyle=":", linewidth=0.8)
    cx.set_xlabel("wall time (s)")
    cx.set_ylabel("dissipation_peak_error (relative to the DNS peak)")
    cx.set_title("peak error against cost", fontsize=10)
    cx.grid(True, which="both", alpha=0.3)
    if cost:
        cx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"figure: {out}")


if __name__ == "__main__":
    main()
