#!/usr/bin/python3
"""Plots of a parameter sweep, from the CSV of `rh1bench sweep ... --csv SWEEP.csv`.

    scripts/plot_sweep.py SWEEP.csv --out DIR [--metric NAME ...] [--x PARAM] [--y PARAM]

One PNG per metric (default: min_zmp_margin, max_torque_ratio, passed), named
sweep_<metric>.png:
  - one swept parameter: the metric against it, failed variants marked with a red cross;
  - two or more: a heatmap over --x and --y (default: the first two parameters), failed
    cells crossed; further parameters are folded into the worst case (the smallest margin,
    the largest ratio, passed only when every variant passed).
Variants that could not be judged (outcome "error"/"bad_input") are left blank.

Uses Debian's python3-matplotlib (hence /usr/bin/python3) with the Agg backend.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# how to fold variants into one cell ("worst case"), how to show the value
WORST = {"min_zmp_margin": min, "zmp_margin_p01": min, "passed": min, "verdict_ok": min}
SCALE = {"min_zmp_margin": (1000, "min ZMP margin [mm]"),
         "zmp_margin_p01": (1000, "ZMP margin 1st percentile [mm]"),
         "max_torque_ratio": (1, "worst |tau| / nominal"),
         "max_speed_ratio": (1, "worst speed / limit"),
         "final_error": (1000, "final error [mm]"),
         "passed": (1, "passed (1) / failed (0)")}


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def sort_key(value):
    v = number(value)
    return (0, v, "") if not math.isnan(v) else (1, 0.0, value)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("csv", help="sweep CSV (rh1bench sweep --csv)")
    parser.add_argument("--out", required=True, help="directory for the PNGs")
    parser.add_argument("--metric", action="append",
                        help="column to plot (repeatable); default: min_zmp_margin, "
                             "max_torque_ratio, passed")
    parser.add_argument("--x", help="parameter on the x axis (default: the first)")
    parser.add_argument("--y", help="parameter on the y axis (default: the second)")
    args = parser.parse_args()

    with open(args.csv, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        rows = list(reader)
    if "variant" not in header or "outcome" not in header:
        sys.exit(f"plot_sweep.py: {args.csv}: not a sweep CSV (no variant/outcome columns)")
    params = header[header.index("variant") + 1:header.index("outcome")]
    if not params:
        sys.exit(f"plot_sweep.py: {args.csv}: no parameter columns")
    x = args.x or params[0]
    y = args.y or (params[1] if len(params) > 1 and params[1] != x else
                   next((p for p in params if p != x), None))
    for p in (x, y):
        if p is not None and p not in params:
            sys.exit(f"plot_sweep.py: {p}: not a swept parameter (have {', '.join(params)})")
    metrics = args.metric or ["min_zmp_margin", "max_torque_ratio", "passed"]
    for m in metrics:
        if m not in header:
            sys.exit(f"plot_sweep.py: {m}: no such column in {args.csv}")
    judged = [r for r in rows if r["outcome"] in ("as_expected", "not_as_expected")]
    os.makedirs(args.out, exist_ok=True)
    name = os.path.splitext(os.path.basename(args.csv))[0]

    for metric in metrics:
        fold = WORST.get(metric, max)
        scale, label = SCALE.get(metric, (1, metric))
        xs = sorted({r[x] for r in rows}, key=sort_key)
        fig, ax = plt.subplots(figsize=(9, 6))
        if y is None:
            # a line over the one parameter
            values, failed = [], []
            for xv in xs:
                cell = [number(r[metric]) for r in judged if r[x] == xv]
                cell = [v for v in cell if not math.isnan(v)]
                values.append(fold(cell) * scale if cell else math.nan)
                failed.append(any(r["passed"] == "0" for r in judged if r[x] == xv))
            pos = [number(v) for v in xs]
            if any(math.isnan(p) for p in pos):
                pos = list(range(len(xs)))
                ax.set_xticks(pos, xs)
            ax.plot(pos, values, "o-", color="tab:blue", label=label)
            bad = [(p, v) for p, v, f in zip(pos, values, failed) if f]
            if bad:
                ax.plot(*zip(*bad), "x", color="tab:red", ms=10, mew=2, label="failed")
            ax.set_xlabel(x)
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            ax.legend(loc="best", fontsize=8)
        else:
            # a heatmap over two parameters, the others folded into the worst case
            ys = sorted({r[y] for r in rows}, key=sort_key)
            grid = np.full((len(ys), len(xs)), math.nan)
            failed = np.zeros_like(grid, dtype=bool)
            for j, yv in enumerate(ys):
                for i, xv in enumerate(xs):
                    cell_rows = [r for r in judged if r[x] == xv and r[y] == yv]
                    cell = [number(r[metric]) for r in cell_rows]
                    cell = [v for v in cell if not math.isnan(v)]
                    if cell:
                        grid[j, i] = fold(cell) * scale
                    failed[j, i] = any(r["passed"] == "0" for r in cell_rows)
            cmap = "RdYlGn" if metric in WORST else "RdYlGn_r"
            image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", aspect="auto",
                              cmap=cmap, interpolation="nearest")
            fig.colorbar(image, ax=ax, label=label)
            ax.set_xticks(range(len(xs)), xs, rotation=45 if len(xs) > 8 else 0)
            ax.set_yticks(range(len(ys)), ys)
            ax.set_xlabel(x)
            ax.set_ylabel(y)
            if grid.size <= 400:
                for j in range(len(ys)):
                    for i in range(len(xs)):
                        if not math.isnan(grid[j, i]):
                            ax.text(i, j, f"{grid[j, i]:.3g}", ha="center", va="center",
                                    fontsize=7)
            fj, fi = np.nonzero(failed)
            if len(fi) and metric != "passed":
                ax.plot(fi, fj, "x", color="k", ms=14, mew=1.2, alpha=0.6, label="failed")
                ax.legend(loc="upper right", fontsize=8)
            others = [p for p in params if p not in (x, y)]
            if others:
                ax.text(0, -0.12, "worst case over " + ", ".join(others), transform=ax.transAxes,
                        fontsize=8)
        ax.set_title(f"{name}: {label}")
        fig.tight_layout()
        path = os.path.join(args.out, f"sweep_{metric}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(path)


if __name__ == "__main__":
    main()
