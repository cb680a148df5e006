#!/usr/bin/env python3
"""Figures of a Parallax benchmark, from bench.csv and the runs' monitor.csv files.

For each scene: <scene>_error_vs_cost.png (the error metrics against the median wall time, log-log: the
speed-accuracy trade; with several solvers, the metrics two or more of them report, when there are any;
the solvers' own estimators, *_native, are left out) and <scene>_series.png (the key time series of every
solver's finest level overlaid, the exact solution dashed). Every measured run is drawn: one that ended
ok, and one that stopped unstable where the scene expects it (open markers, "stopped unstable at t = ..."
in the legend; its errors are those of the time it reached).

usage: bench_figures.py BENCH_CSV OUT_DIR
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {"exact": "black", "eulerian": "tab:blue", "lagrangian": "tab:green", "sph": "tab:red"}
SERIES = ["kinetic_energy", "front_position"]
SERIES_PREFIXES = ["drag_", "lift_", "gauge_", "probe_"]


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return math.nan
    return v


def is_error(column):
    if "_native" in column:
        return False
    return column.startswith("error:") or (column.startswith("metric:") and
                                           ("error" in column or "deviation" in column))


def measured(row):
    """An ok run, or one that stopped unstable as the scene expects (bench.csv's `measured`)."""
    if "measured" in row and row["measured"] != "":
        return row["measured"] == "1"
    return row["status"] == "ok" or (row["status"] == "unstable" and row.get("expect") == "unstable")


def stopped_early(row):
    return row["status"] == "unstable" and measured(row)


def stop_note(rows):
    """' (stopped unstable at t = ...)' for the solver's runs that did, else ''."""
    times = sorted({f"{number(r.get('time_s')):.3g}" for r in rows if stopped_early(r)})
    return f" (stopped unstable at t = {', '.join(times)} s)" if times else ""


def error_vs_cost(scene, rows, out_dir):
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    drawn = 0
    columns = [c for c in rows[0].keys() if is_error(c)]
    solvers = sorted({r["solver"] for r in rows})

    def reporting(column):
        return {r["solver"] for r in rows if measured(r) and number(r[column]) > 0}

    shared = [c for c in columns if len(reporting(c)) >= 2]
    if shared:
        columns = shared  # side by side: what the solvers have in common
    markers = "osD^v<>px*"
    for si, solver in enumerate(solvers):
        mine = sorted((r for r in rows if r["solver"] == solver and measured(r)),
                      key=lambda r: int(r["level"]))
        for mi, column in enumerate(columns):
            pts = [(number(r["wall_median_s"]), number(r[column]), stopped_early(r)) for r in mine]
            pts = [p for p in pts if p[0] > 0 and p[1] > 0 and math.isfinite(p[1])]
            if not pts:
                continue
            colour = COLOURS.get(solver, f"C{si}")
            marker = markers[mi % len(markers)]
            early = any(p[2] for p in pts)
            label = f"{solver}: {column.split(':', 1)[1]}{stop_note(mine)}"
            # Open markers and a dashed line: runs that stopped unstable as the scene expects.
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], color=colour, label=label,
                      marker=marker, linestyle="--" if early else "-",
                      markerfacecolor="none" if early else colour)
            drawn += 1
    if not drawn:
        plt.close(fig)
        return None
    # A solver that ran but has no positive error to draw still gets its legend line.
    for si, solver in enumerate(solvers):
        labels = [h.get_label() for h in ax.get_lines()]
        if any(lab.startswith(solver + ":") for lab in labels):
            continue
        if not any(r["solver"] == solver and measured(r) for r in rows):
            continue
        why = "the reference: no error to draw" if solver == "exact" else "no error metric in common"
        ax.plot([], [], color=COLOURS.get(solver, f"C{si}"), marker="o", label=f"{solver}: {why}")
    ax.set_xlabel("wall time per run, median (s)")
    ax.set_ylabel("error (relative)")
    ax.set_title(f"{scene}: error against cost (each point one level)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    path = os.path.join(out_dir, f"{scene}_error_vs_cost.png")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def read_monitor(path):
    with open(path) as f:
        reader = csv.DictReader(f)
        data = {k: [] for k in reader.fieldnames}
        for row in reader:
            for k in data:
                data[k].append(number(row[k]))
    return data


def series(scene, rows, out_dir):
    finest = {}
    for r in rows:
        if not measured(r):
            continue
        best = finest.get(r["solver"])
        if best is None or int(r["level"]) > int(best["level"]):
            finest[r["solver"]] = r
    monitors = {}
    for solver, r in finest.items():
        path = os.path.join(r["run_dir"], "monitor.csv")
        if os.path.exists(path):
            monitors[solver] = read_monitor(path)
    names = []
    for data in monitors.values():
        for k in data:
            wanted = k in SERIES or any(k.startswith(p) for p in SERIES_PREFIXES)
            if wanted and k not in names:
                names.append(k)
    names = names[:6]
    if not names:
        return None
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.4 * len(names)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        for solver, data in sorted(monitors.items()):
            if name not in data:
                continue
            style = dict(color="black", linestyle="--", linewidth=1.2) if solver == "exact" else \
                dict(color=COLOURS.get(solver), linewidth=1.0)
            label = f"{solver} (level {finest[solver]['level']}){stop_note([finest[solver]])}"
            ax.plot(data["t"], data[name], label=label, **style)
            if stopped_early(finest[solver]) and data["t"]:  # where it stopped: an open marker
                ax.plot([data["t"][-1]], [data[name][-1]], marker="o", markerfacecolor="none",
                        color=style["color"], linestyle="none")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].set_title(f"{scene}: time series, finest level of each solver")
    path = os.path.join(out_dir, f"{scene}_series.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    bench_csv, out_dir = sys.argv[1], sys.argv[2]
    with open(bench_csv) as f:
        rows = list(csv.DictReader(f))
    for scene in sorted({r["scene"] for r in rows}):
        mine = [r for r in rows if r["scene"] == scene]
        for path in (error_vs_cost(scene, mine, out_dir), series(scene, mine, out_dir)):
            if path:
                print(f"figure: {path}")


if __name__ == "__main__":
    main()
