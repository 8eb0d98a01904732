#!/usr/bin/python3
"""Plots of one rh1bench run, from its telemetry CSV (DESIGN.md, "Files it writes").

    scripts/plot_run.py TELEMETRY.csv [--report R.json] [--info INFO.json] [--plan PLAN.csv]
                        [--only NAME,...] [--prefix P] [--format png|svg] --out DIR

Writes into DIR:
  zmp.png         measured vs reference ZMP, x and y against time (with the ZMP margin)
  path_top.png    the path seen from above: ZMP, reference ZMP, COM, base, the footsteps
                  and double-support polygons (paper Figs. 3, 7); without foot poses the
                  footsteps are placed where the ZMP reference dwells in single support
  com_zmp.png     COM and ZMP against time, x and y (paper Fig. 7)
  torques.png     support-leg torques of hip roll/pitch, knee, ankle pitch/roll against
                  their nominal torques (paper Fig. 5)
  knee_speed.png  knee speeds against their limit (paper Fig. 9)
  torque_ratio.png  |torque| / nominal of every joint against time (the torque criterion)
  joint_ranges.png  every joint's angle against its MJCF range (the joint-range criterion)

--only picks some of them by name (e.g. zmp,torque_ratio,joint_ranges: the failure plots
`rh1bench suite --out` renders), --prefix goes before each file name (NAME. gives
NAME.zmp.png) and --format svg writes SVG. With --report, the first failure's time is
marked on every plot against time (a red dotted line), where the video marks it too.

Nominal torques and speed limits come from `rh1bench info --json`: pass its output as
--info, or let the script run the binary (--bench, default build/app/rh1bench). Foot poses
(lfoot_x, lfoot_y, lfoot_yaw, rfoot_...) are read from the telemetry when it has them, else
from a plan CSV (`rh1bench plan --csv`) given with --plan.

Uses Debian's python3-matplotlib (hence /usr/bin/python3) with the Agg backend: no display.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUPPORT_JOINTS = ["hip_roll", "hip_pitch", "knee_pitch", "ankle_pitch", "ankle_roll"]
FOOT_SIZE = (0.22, 0.13)  # [m] sole box of mjcf/rh1.xml (half-sizes 0.11 x 0.065)


def read_csv(path):
    """Columns of a CSV as numpy arrays (floats where they parse, else strings)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    columns = {}
    for i, name in enumerate(header):
        values = [r[i] if i < len(r) else "" for r in rows]
        try:
            columns[name] = np.array([float(v) if v != "" else math.nan for v in values])
        except ValueError:
            columns[name] = np.array(values)
    return columns


def model_info(args):
    """rh1bench info --json, from --info or by running the binary (argv list, no shell)."""
    if args.info:
        with open(args.info) as f:
            return json.load(f)
    try:
        text = subprocess.run([args.bench, "info", "--json"], check=True, capture_output=True,
                              text=True, timeout=60).stdout
        return json.loads(text)
    except (OSError, subprocess.SubprocessError, ValueError) as e:
        print(f"plot_run.py: no model info ({e}); plots without limits", file=sys.stderr)
        return None


def shade_support(ax, t, support):
    """Single-support phases as light bands (left blue, right orange)."""
    if support is None or support.dtype.kind not in "US":
        return
    for side, colour in (("L", "tab:blue"), ("R", "tab:orange")):
        on = support == side
        edges = np.flatnonzero(np.diff(np.concatenate(([0], on.astype(int), [0]))))
        for a, b in zip(edges[::2], edges[1::2]):
            ax.axvspan(t[a], t[min(b, len(t) - 1)], color=colour, alpha=0.08, lw=0)


def mark_failure(ax, label=True):
    """The first failure's time as a red dotted line (nothing when the run did not fail)."""
    if FAILURE["t"] is None:
        return
    ax.axvline(FAILURE["t"], color="tab:red", ls=":", lw=1.4,
               label=f"first failure: {FAILURE['what']} at {FAILURE['t']:.3f} s" if label else None)


def first_failure(report):
    """(time, criterion) of the report's earliest failure, or (None, "")."""
    failures = [f for f in (report or {}).get("failures") or []
                if isinstance(f.get("time"), (int, float))]
    if not failures:
        return None, ""
    f = min(failures, key=lambda f: f["time"])
    return float(f["time"]), f.get("criterion", "")


def min_span(ax, span):
    """At least `span` of y range, so that a constant signal does not magnify float noise."""
    lo, hi = ax.get_ylim()
    if hi - lo < span:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - span / 2, mid + span / 2)


def title_of(report, fallback):
    if not report:
        return fallback
    verdict = "PASS" if report.get("passed") else "FAIL"
    ok = "as expected" if report.get("verdict_ok") else "NOT as expected"
    return f"{report.get('scenario', fallback)}: {verdict} ({ok})"


OUTPUT = {"prefix": "", "format": "png"}  # set from the command line in main()
FAILURE = {"t": None, "what": ""}  # the first failure, marked on plots against time


def save(fig, out, name):
    name = OUTPUT["prefix"] + os.path.splitext(name)[0] + "." + OUTPUT["format"]
    path = os.path.join(out, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(path)


def plot_zmp(c, report, out, title):
    t = c["t"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True,
                             gridspec_kw={"height_ratios": [2, 2, 1.3]})
    for ax, axis in zip(axes[:2], ("x", "y")):
        shade_support(ax, t, c.get("support"))
        mark_failure(ax, label=axis == "x")
        ax.plot(t, c[f"zmp_ref_{axis}"], color="tab:green", lw=1.5, label="reference")
        ax.plot(t, c[f"zmp_{axis}"], color="tab:red", lw=0.8, label="measured")
        ax.set_ylabel(f"ZMP {axis} [m]")
        min_span(ax, 0.02)
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    ax = axes[2]
    ax.plot(t, c["zmp_margin"] * 1000, color="k", lw=0.8, label="margin")
    if report and report.get("failures") is not None:
        limit = next((f["limit"] for f in report["failures"] if f["criterion"] == "zmp_margin"),
                     None)
        if limit is not None:
            ax.axhline(limit * 1000, color="tab:red", ls="--", lw=1, label="limit")
    ax.axhline(0, color="0.5", lw=0.6)
    mark_failure(ax, label=False)
    ax.set_ylabel("margin [mm]")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    axes[0].set_title(title + " - ZMP measured vs reference (bands: single support L/R)")
    fig.tight_layout()
    save(fig, out, "zmp.png")


def foot_corners(x, y, yaw):
    hx, hy = FOOT_SIZE[0] / 2, FOOT_SIZE[1] / 2
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    rot = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    return local @ rot.T + np.array([x, y])


def hull(points):
    """Convex hull (monotone chain) of 2-D points, counter-clockwise."""
    pts = sorted(map(tuple, points))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def footsteps(feet):
    """(x, y, yaw, side) of each footstep: the foot's pose when it starts supporting, and the
    double-support polygons (hull of both soles at the start of each double support)."""
    support = feet["support"]
    steps, polygons = [], []
    for side, prefix in (("L", "lfoot"), ("R", "rfoot")):
        on = (support == side) | (support == "D")
        starts = np.flatnonzero(np.diff(np.concatenate(([0], on.astype(int)))) == 1)
        for i in starts:
            steps.append((feet[f"{prefix}_x"][i], feet[f"{prefix}_y"][i],
                          feet[f"{prefix}_yaw"][i], side))
    d = support == "D"
    for i in np.flatnonzero(np.diff(np.concatenate(([0], d.astype(int)))) == 1):
        corners = np.vstack([foot_corners(feet[f"{p}_x"][i], feet[f"{p}_y"][i], feet[f"{p}_yaw"][i])
                             for p in ("lfoot", "rfoot")])
        polygons.append(hull(corners))
    return steps, polygons


def footsteps_from_reference(c):
    """Without foot poses: each single-support phase's footstep where the ZMP reference
    dwells (mid-phase; the reference sits on the support foot, DESIGN.md), turned by the base
    yaw; double-support polygons as the hulls of consecutive footsteps."""
    support = c.get("support")
    if support is None or support.dtype.kind not in "US":
        return [], []
    steps = []
    for side in ("L", "R"):
        on = support == side
        edges = np.flatnonzero(np.diff(np.concatenate(([0], on.astype(int), [0]))))
        for a, b in zip(edges[::2], edges[1::2]):
            i = (a + b - 1) // 2
            steps.append((a, c["zmp_ref_x"][i], c["zmp_ref_y"][i], c["base_yaw"][i], side))
    steps.sort()
    polygons = [hull(np.vstack([foot_corners(*s0[1:4]), foot_corners(*s1[1:4])]))
                for s0, s1 in zip(steps, steps[1:])]
    return [s[1:] for s in steps], polygons


def plot_path(c, feet, out, title):
    fig, ax = plt.subplots(figsize=(9, 7))
    steps, polygons = footsteps(feet) if feet is not None else footsteps_from_reference(c)
    if steps:
        for poly in polygons:
            ax.add_patch(Polygon(poly, closed=True, fc="gold", ec="none", alpha=0.10))
        for x, y, yaw, side in steps:
            colour = "tab:blue" if side == "L" else "tab:orange"
            ax.add_patch(Polygon(foot_corners(x, y, yaw), closed=True, fc="none", ec=colour,
                                 lw=0.9, alpha=0.8))
            ax.plot(x, y, "+", color=colour, ms=7)
        origin = "" if feet is not None else " (at the ZMP reference)"
        ax.plot([], [], color="tab:blue", lw=1, label="left footsteps" + origin)
        ax.plot([], [], color="tab:orange", lw=1, label="right footsteps" + origin)
        if polygons:
            ax.fill([], [], fc="gold", alpha=0.3, label="double-support polygons")
    ax.plot(c["zmp_ref_x"], c["zmp_ref_y"], color="tab:green", lw=1.5, label="ZMP reference")
    ax.plot(c["zmp_x"], c["zmp_y"], color="tab:red", lw=0.6, alpha=0.8, label="ZMP measured")
    ax.plot(c["com_x"], c["com_y"], color="tab:blue", lw=1.5, ls="--", label="COM")
    ax.plot(c["base_x"], c["base_y"], color="0.3", lw=1, ls=":", label="base")
    ax.plot(c["base_x"][:1], c["base_y"][:1], "ko", ms=4, label="start")
    # at least half a metre each way, so that a stand reads at the scale of the feet
    xs = np.concatenate([c["base_x"], c["com_x"]])
    ys = np.concatenate([c["base_y"], c["com_y"]])
    for setter, v in ((ax.set_xlim, xs), (ax.set_ylim, ys)):
        lo, hi = np.nanmin(v), np.nanmax(v)
        if hi - lo < 0.5:
            setter(0.5 * (lo + hi) - 0.25, 0.5 * (lo + hi) + 0.25)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title + " - seen from above")
    fig.tight_layout()
    save(fig, out, "path_top.png")


def plot_com_zmp(c, out, title):
    t = c["t"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    for ax, axis in zip(axes, ("x", "y")):
        shade_support(ax, t, c.get("support"))
        ax.plot(t, c[f"zmp_ref_{axis}"], color="tab:green", lw=1.2, label="ZMP reference")
        ax.plot(t, c[f"zmp_{axis}"], color="tab:red", lw=0.6, alpha=0.7, label="ZMP measured")
        ax.plot(t, c[f"com_{axis}"], color="tab:blue", lw=1.5, label="COM")
        ax.set_ylabel(f"{axis} [m]")
        min_span(ax, 0.02)
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[1].set_xlabel("t [s]")
    axes[0].set_title(title + " - COM and ZMP")
    fig.tight_layout()
    save(fig, out, "com_zmp.png")


def joint_limits(info):
    if not info:
        return {}
    return {j["name"]: j for j in info.get("joints", [])}


def plot_torques(c, limits, out, title):
    t = c["t"]
    support = c.get("support")
    fig, axes = plt.subplots(len(SUPPORT_JOINTS), 1, figsize=(10, 11), sharex=True)
    for ax, joint in zip(axes, SUPPORT_JOINTS):
        left, right = c.get(f"tau_l_{joint}"), c.get(f"tau_r_{joint}")
        if left is None or right is None:
            ax.set_visible(False)
            continue
        shade_support(ax, t, support)
        ax.plot(t, left, color="tab:blue", lw=0.6, alpha=0.6, label="left")
        ax.plot(t, right, color="tab:orange", lw=0.6, alpha=0.6, label="right")
        # the support leg's torque: the leg on the ground (both: the larger one)
        if support is not None and support.dtype.kind in "US":
            both = np.where(np.abs(left) >= np.abs(right), left, right)
            leg = np.where(support == "L", left, np.where(support == "R", right, both))
            ax.plot(t, leg, color="k", lw=1.1, label="support leg")
        nominal = limits.get(f"l_{joint}", {}).get("nominal_torque_nm")
        if nominal:
            ax.axhline(nominal, color="tab:red", ls="--", lw=1, label=f"nominal {nominal:g} N m")
            ax.axhline(-nominal, color="tab:red", ls="--", lw=1)
        ax.set_ylabel(f"{joint}\n[N m]", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7, ncol=4)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(title + " - support-leg torques vs nominal")
    fig.tight_layout()
    save(fig, out, "torques.png")


def plot_knee_speed(c, limits, out, title):
    t = c["t"]
    fig, ax = plt.subplots(figsize=(10, 4))
    shade_support(ax, t, c.get("support"))
    for side, colour in (("l", "tab:blue"), ("r", "tab:orange")):
        qd = c.get(f"qd_{side}_knee_pitch")
        if qd is not None:
            ax.plot(t, np.abs(qd), color=colour, lw=0.9, label=f"|knee speed| {side}")
    limit = limits.get("l_knee_pitch", {}).get("max_speed_rad_s")
    if limit:
        ax.axhline(limit, color="tab:red", ls="--", lw=1, label=f"limit {limit:g} rad/s")
    ax.set_ylabel("rad/s")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title + " - knee speed vs limit")
    fig.tight_layout()
    save(fig, out, "knee_speed.png")


def plot_torque_ratio(c, limits, report, out, title):
    """|tau| / nominal for every joint with a nominal torque; the six highest peaks named."""
    t = c["t"]
    ratios = {}
    for name, j in limits.items():
        tau, nominal = c.get(f"tau_{name}"), j.get("nominal_torque_nm")
        if tau is not None and nominal:
            ratios[name] = np.abs(tau) / nominal
    fig, ax = plt.subplots(figsize=(10, 5))
    shade_support(ax, t, c.get("support"))
    if not ratios:
        ax.text(0.5, 0.5, "no nominal torques (rh1bench info --json unavailable)",
                ha="center", va="center", transform=ax.transAxes)
    ranked = sorted(ratios, key=lambda n: -np.nanmax(ratios[n]))
    for i, name in enumerate(ranked):
        r = ratios[name]
        if i < 6:
            ax.plot(t, r, lw=0.9, label=f"{name} (peak {np.nanmax(r):.2f})")
        else:
            ax.plot(t, r, color="0.6", lw=0.5, alpha=0.6,
                    label="other joints" if i == 6 else None)
    # the scenario's limit is in the report only when it failed; 1 x nominal is DESIGN's default
    limit = next((f["limit"] for f in (report or {}).get("failures") or []
                  if f.get("criterion") == "torque"), 1.0)
    ax.axhline(limit, color="tab:red", ls="--", lw=1, label=f"limit {limit:g}")
    mark_failure(ax)
    ax.set_ylabel("|torque| / nominal")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=7, ncol=2)
    ax.set_title(title + " - torque ratio per joint")
    fig.tight_layout()
    save(fig, out, "torque_ratio.png")


def plot_joint_ranges(c, limits, out, title):
    """Every joint's angle [deg] against its range (red: the bounds), one small panel each."""
    t = c["t"]
    names = [n for n in limits if f"q_{n}" in c] or \
        [k[2:] for k in c if k.startswith("q_") and not k.startswith("qd_")]
    cols = 3
    rows = max(1, math.ceil(len(names) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(12, 1.6 * rows + 0.8), sharex=True,
                             squeeze=False)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, names):
        q = np.degrees(c[f"q_{name}"])
        lo, hi = limits.get(name, {}).get("range_deg", (None, None))
        outside = lo is not None and (np.nanmin(q) < lo - 0.5 or np.nanmax(q) > hi + 0.5)
        ax.plot(t, q, color="tab:red" if outside else "tab:blue", lw=0.8)
        if lo is not None:
            ax.axhline(lo, color="tab:red", ls="--", lw=0.8)
            ax.axhline(hi, color="tab:red", ls="--", lw=0.8)
            pad = 0.08 * (hi - lo)
            ax.set_ylim(min(lo - pad, np.nanmin(q)), max(hi + pad, np.nanmax(q)))
        mark_failure(ax, label=False)
        ax.set_title(name + (" OUT OF RANGE" if outside else ""), fontsize=8,
                     color="tab:red" if outside else "k")
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]", fontsize=8)
    fig.suptitle(title + " - joint angles [deg] against their ranges", fontsize=10)
    fig.tight_layout()
    save(fig, out, "joint_ranges.png")


PLOTS = ("zmp", "path_top", "com_zmp", "torques", "knee_speed", "torque_ratio", "joint_ranges")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("telemetry", help="telemetry CSV (rh1bench run --telemetry)")
    parser.add_argument("--report", help="report JSON of the same run (title, ZMP limit)")
    parser.add_argument("--info", help="output of `rh1bench info --json` (nominal torques)")
    parser.add_argument("--bench", default=os.path.join(REPO, "build", "app", "rh1bench"),
                        help="rh1bench binary run for `info --json` when --info is absent")
    parser.add_argument("--plan", help="plan CSV (rh1bench plan --csv) for the footsteps")
    parser.add_argument("--out", required=True, help="directory for the PNGs")
    parser.add_argument("--only", help="comma-separated plots to make: " + ",".join(PLOTS))
    parser.add_argument("--prefix", default="", help="before each file name, e.g. 'stand.'")
    parser.add_argument("--format", default="png", choices=("png", "svg"))
    args = parser.parse_args()
    only = args.only.split(",") if args.only else list(PLOTS)
    unknown = [p for p in only if p not in PLOTS]
    if unknown:
        sys.exit(f"plot_run.py: unknown plot(s) {unknown}; known: {','.join(PLOTS)}")
    OUTPUT["prefix"], OUTPUT["format"] = args.prefix, args.format

    c = read_csv(args.telemetry)
    missing = [k for k in ("t", "zmp_x", "zmp_y", "zmp_ref_x", "zmp_ref_y", "com_x", "com_y",
                           "base_x", "base_y", "zmp_margin") if k not in c]
    if missing:
        sys.exit(f"plot_run.py: {args.telemetry}: not a telemetry CSV (missing {missing})")
    report = None
    if args.report:
        with open(args.report) as f:
            report = json.load(f)
    feet = None
    if all(k in c for k in ("lfoot_x", "lfoot_yaw", "rfoot_x", "rfoot_yaw")):
        feet = c
    elif args.plan:
        feet = read_csv(args.plan)
    limits = joint_limits(model_info(args))
    title = title_of(report, os.path.splitext(os.path.basename(args.telemetry))[0])
    FAILURE["t"], FAILURE["what"] = first_failure(report)

    os.makedirs(args.out, exist_ok=True)
    makers = {
        "zmp": lambda: plot_zmp(c, report, args.out, title),
        "path_top": lambda: plot_path(c, feet, args.out, title),
        "com_zmp": lambda: plot_com_zmp(c, args.out, title),
        "torques": lambda: plot_torques(c, limits, args.out, title),
        "knee_speed": lambda: plot_knee_speed(c, limits, args.out, title),
        "torque_ratio": lambda: plot_torque_ratio(c, limits, report, args.out, title),
        "joint_ranges": lambda: plot_joint_ranges(c, limits, args.out, title),
    }
    for name in only:
        makers[name]()


if __name__ == "__main__":
    main()
