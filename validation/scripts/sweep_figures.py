#!/usr/bin/env python3
"""Figures of a Parallax sweep, from sweep.csv (validation/sweep.h).

- Two keys: stability_map.png. Each point coloured by how it ended (ok, unstable, refused, failed),
  its shade the fraction of the end time the run lasted; where the solver starts refusing drawn
  (with a swept step, its stable step; otherwise a line between the last point it takes and the
  first it would refuse) and, with a swept step, each of its bounds, so that the measured edge
  stands beside the predicted one. With Gerstner's wave, a panel of its own instability from the
  linear stability analysis (rate, and e-folds over the run). Axes are log where the values are
  geometrically spaced.
- error_vs_cost.png: per error metric, each point that ended ok against its wall time, one series
  per value of the second key, each with its Pareto front (no other point of the series both
  cheaper and more accurate) joined.
- One key: metrics.png, each metric of the ok and unstable points against the value.

usage: sweep_figures.py SWEEP_CSV OUT_DIR
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STATUS_COLOURS = {"ok": "tab:green", "unstable": "tab:orange", "refused": "tab:gray",
                  "failed": "tab:red"}


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def geometric(values):
    v = sorted(set(x for x in values if math.isfinite(x)))
    if len(v) < 3 or v[0] <= 0:
        return False
    ratios = [v[i + 1] / v[i] for i in range(len(v) - 1)]
    steps = [v[i + 1] - v[i] for i in range(len(v) - 1)]
    return max(ratios) / min(ratios) < max(steps) / min(steps)


def lasted(row):
    if row["status"] in ("failed", "refused"):
        return 1.0
    t, end = number(row["time_s"]), number(row["end_time_s"])
    if not (math.isfinite(t) and math.isfinite(end) and end > 0):
        return 1.0 if row["status"] == "ok" else 0.3
    return max(0.35, min(1.0, t / end))


def is_step(key):
    return key == "time.dt" or key.endswith(".dt")


RATE, EFOLDS = "metric:linear_instability_rate", "metric:linear_instability_efolds"


def refusal_edge(ax, rows, xk, yk):
    """Where the solver starts refusing along each row. With a swept step and the recorded stable
    step (stable_dt_s, the step a fixed dt is checked against), that step itself; otherwise a
    dashed line between the last point the solver takes and the first it would refuse."""
    if is_step(xk) and "stable_dt_s" in rows[0]:
        pts = sorted(set((number(r[yk]), number(r["stable_dt_s"])) for r in rows
                         if math.isfinite(number(r["stable_dt_s"]))))
        if pts:
            ax.plot([p[1] for p in pts], [p[0] for p in pts], "k-", lw=2, zorder=2,
                    label="stable step (refused above without --beyond-bounds)")
            return
    edge_x, edge_y = [], []
    for y in sorted(set(number(r[yk]) for r in rows)):
        line = sorted((r for r in rows if number(r[yk]) == y), key=lambda r: number(r[xk]))
        last_in = None
        for r in line:
            if r["within_bounds"] == "1":
                last_in = number(r[xk])
            elif last_in is not None:
                x = number(r[xk])
                edge_x.append(math.sqrt(last_in * x) if geometric([last_in, x, x * x / last_in])
                              and last_in > 0 else 0.5 * (last_in + x))
                edge_y.append(y)
                break
    if edge_x:
        ax.plot(edge_x, edge_y, "k--", lw=1.5, label="refused beyond (without --beyond-bounds)",
                zorder=2)


def instability_panel(ax, rows, yk):
    """Gerstner's wave: the growth rate of its own instability from the linear stability analysis
    (metric linear_instability_rate), as e-folds: over the whole run (the bar), and reached when
    each run stopped (orange) or ended (green). A run the wave's instability stops has grown its
    seed (the step's own error, larger at larger steps) by a few e-folds to a grid-scale
    departure; one stopped at a small fraction of an e-fold was stopped by its step."""
    for y in sorted(set(number(r[yk]) for r in rows)):
        line = [r for r in rows if number(r[yk]) == y]
        rated = [number(r.get(RATE)) for r in line if math.isfinite(number(r.get(RATE)))]
        if not rated:
            continue
        rate = rated[0]  # the analysis' rate at this steepness (a run stopped by the guard has none)
        full = max(rate * number(r["end_time_s"]) for r in line)
        ax.plot([1e-4, max(full, 1e-4)], [y, y], "-", color="0.6", lw=5, alpha=0.5, zorder=1)
        ax.annotate(f"{rate:.3g} 1/s", (max(full, 1e-4), y), fontsize=7, xytext=(4, -3),
                    textcoords="offset points")
        for r in line:
            reached = number(r.get(EFOLDS))
            if not math.isfinite(reached):
                reached = rate * number(r["time_s"])
            if r["status"] in STATUS_COLOURS and math.isfinite(reached) and reached > 0:
                ax.scatter(max(reached, 1e-4), y, s=30, color=STATUS_COLOURS[r["status"]],
                           edgecolors="black", linewidths=0.4, zorder=3)
    ax.set_xscale("log")
    ax.set_xlim(1e-4, None)
    ax.set_xlabel("e-folds of the linear instability (rate x time)")
    ax.set_title("linear stability analysis: rate, and\ne-folds over the run (bar) and at the end (dots)",
                 fontsize=8)
    ax.grid(True, which="both", alpha=0.3)


def stability_map(rows, keys, out):
    xk, yk = keys
    rated = RATE in rows[0] and any(math.isfinite(number(r[RATE])) for r in rows)
    if rated:
        fig, (ax, side) = plt.subplots(1, 2, figsize=(11, 5), sharey=True,
                                       gridspec_kw={"width_ratios": [2, 1]})
    else:
        fig, ax = plt.subplots(figsize=(7, 5))
    for status, colour in STATUS_COLOURS.items():
        sel = [r for r in rows if r["status"] == status]
        if not sel:
            continue
        for i, r in enumerate(sel):
            ax.scatter(number(r[xk]), number(r[yk]), s=90, color=colour, alpha=lasted(r),
                       edgecolors="black", linewidths=0.5,
                       label=f"{status} ({len(sel)})" if i == 0 else None, zorder=3)
    refusal_edge(ax, rows, xk, yk)
    # A swept time step: each of the solver's bounds is a step, drawn where it lies on each row.
    if is_step(xk):
        styles = iter(["-", ":", "-.", (0, (5, 1)), (0, (1, 3))])
        for c in [c for c in rows[0].keys() if c.startswith("bound:")]:
            pts = sorted(set((number(r[yk]), number(r[c])) for r in rows
                             if math.isfinite(number(r[c])) and number(r[c]) > 0))
            if pts:
                ax.plot([p[1] for p in pts], [p[0] for p in pts], linestyle=next(styles, "-"),
                        color="tab:blue", lw=1.2, label=c.split(":", 1)[1], zorder=2)
    xs = [number(r[xk]) for r in rows]
    ys = [number(r[yk]) for r in rows]
    if geometric(xs):
        ax.set_xscale("log")
    if geometric(ys):
        ax.set_yscale("log")
    ax.set_xlabel(xk)
    ax.set_ylabel(yk)
    ax.set_title("stability map (shade: fraction of the end time reached)")
    ax.grid(True, alpha=0.3)
    # Below the map, where it hides no point.
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False)
    if rated:
        instability_panel(side, rows, yk)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "stability_map.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def pareto(points):
    """Indices of the points no other point beats in both cost and error."""
    front = []
    best = math.inf
    for i in sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1])):
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def error_vs_cost(rows, columns, keys, out):
    """Per error metric (at most four), the ok points' error against wall time; with two keys one
    series per value of the second (each its own problem: a Reynolds number, a kernel), each with
    its Pareto front joined and its points labelled by the first key's value."""
    errors = [c for c in columns if c.startswith("error:") or
              (c.startswith("metric:") and ("_error" in c or "deviation" in c) and
               "_native" not in c)]
    ok = [r for r in rows if r["status"] == "ok"]
    errors = [c for c in errors
              if any(math.isfinite(number(r[c])) and number(r[c]) > 0 for r in ok)][:4]
    if not errors:
        return
    groups = sorted(set(r[keys[1]] for r in ok)) if len(keys) > 1 else [None]
    fig, axes = plt.subplots(1, len(errors), figsize=(5.5 * len(errors), 4.5), squeeze=False)
    for ax, c in zip(axes.flat, errors):
        for g in groups:
            sel = [r for r in ok if g is None or r[keys[1]] == g]
            pts = [(number(r["wall_median_s"]), abs(number(r[c])), r) for r in sel]
            pts = [p for p in pts if math.isfinite(p[0]) and math.isfinite(p[1]) and p[1] > 0]
            if not pts:
                continue
            label = "" if g is None else f"{keys[1]} = {g}"
            line = ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=22, alpha=0.6,
                              label=label or None)
            front = pareto([(p[0], p[1]) for p in pts])
            ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "-", lw=1.2,
                    color=line.get_facecolor()[0])
            for i in front[:6]:
                ax.annotate(pts[i][2][keys[0]], (pts[i][0], pts[i][1]), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s, median)")
        ax.set_title(c.split(":", 1)[1], fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        if len(groups) > 1:
            ax.legend(fontsize=7)
    axes.flat[0].set_ylabel(f"error (ok points; labels: {keys[0]}; line: Pareto front)",
                            fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error_vs_cost.png"), dpi=100)
    plt.close(fig)


def metrics_against_value(rows, columns, key, out):
    metrics = [c for c in columns if c.startswith("metric:") or c.startswith("error:")]
    metrics = [c for c in metrics if any(math.isfinite(number(r[c])) for r in rows)][:12]
    if not metrics:
        return
    n = len(metrics)
    cols = 3 if n > 4 else n
    nrows = (n + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(4 * cols, 3 * nrows), squeeze=False)
    xs_all = [number(r[key]) for r in rows]
    for ax, c in zip(axes.flat, metrics):
        for status in ("ok", "unstable"):
            sel = [r for r in rows if r["status"] == status and math.isfinite(number(r[c]))]
            ax.plot([number(r[key]) for r in sel], [number(r[c]) for r in sel], "o",
                    color=STATUS_COLOURS[status], label=status)
        if geometric(xs_all):
            ax.set_xscale("log")
        ax.set_title(c.split(":", 1)[1] + (" (error)" if c.startswith("error:") else ""),
                     fontsize=8)
        ax.set_xlabel(key, fontsize=8)
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "metrics.png"), dpi=100)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1], newline="") as f:
        reader = csv.DictReader(f)
        columns = reader.fieldnames
        rows = list(reader)
    keys = [c for c in columns[1:columns.index("status")]]
    if not rows:
        sys.exit("sweep_figures: no points in " + sys.argv[1])
    if len(keys) == 2:
        stability_map(rows, keys, sys.argv[2])
    else:
        metrics_against_value(rows, columns, keys[0], sys.argv[2])
    error_vs_cost(rows, columns, keys, sys.argv[2])


if __name__ == "__main__":
    main()
