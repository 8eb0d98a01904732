#!/usr/bin/python3
"""Polar plot of a walking envelope, from `rh1bench envelope ... --out DIR` (DIR/envelope.json).

    scripts/plot_envelope.py envelope.json --out envelope.png

Two polar panels: the largest passing walking speed [km/h] by heading (0 deg forwards,
90 deg to the left) and the largest passing push impulse [N s] by direction of the force.
The largest pass of each measured direction is a blue point (joined around the circle when
every direction was measured); the first failing value above it a red cross, labelled with
the criterion that binds there. Ramps and stairs are listed beneath. Directions a shard did
not measure are left out.

Uses Debian's python3-matplotlib (hence /usr/bin/python3) with the Agg backend.
"""

import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def panel(ax, quantities, angle_key, title, unit):
    ax.set_title(title, pad=14)
    ax.set_theta_zero_location("N")  # forwards up
    ax.set_theta_direction(1)        # counter-clockwise: left is to the left
    points = sorted((math.radians(q[angle_key]), q) for q in quantities)
    if not points:
        ax.text(0, 0, "not measured", ha="center", va="center")
        return
    upper = max(q["upper"] for _, q in points)
    ax.set_rlim(0, upper)
    th = [t for t, _ in points]
    passed = [q["largest_pass"] for _, q in points]
    if len(points) >= 3:
        ax.fill(th + th[:1], passed + passed[:1], color="tab:blue", alpha=0.2)
        ax.plot(th + th[:1], passed + passed[:1], color="tab:blue", lw=1.5)
    ax.plot(th, passed, "o", color="tab:blue", label="largest pass")
    labelled = False
    for t, q in points:
        if q.get("first_fail") is None:
            continue
        ax.plot([t], [q["first_fail"]], "x", color="tab:red", ms=8,
                label=None if labelled else "first fail")
        labelled = True
        binding = (q.get("binding") or {}).get("criterion", "")
        ax.annotate(binding, (t, q["first_fail"]), fontsize=7, color="tab:red",
                    xytext=(4, 4), textcoords="offset points")
    for t, q in points:
        ax.annotate("%.3g" % q["largest_pass"], (t, q["largest_pass"]), fontsize=7,
                    color="tab:blue", xytext=(-4, -10), textcoords="offset points")
    ax.set_xlabel(unit)
    ax.legend(loc="lower left", bbox_to_anchor=(-0.15, -0.15), fontsize=7)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("envelope", help="envelope.json")
    parser.add_argument("--out", required=True, help="PNG to write")
    args = parser.parse_args()
    with open(args.envelope) as f:
        doc = json.load(f)
    quantities = doc.get("quantities", [])
    speeds = [q for q in quantities if q.get("kind") == "speed"]
    pushes = [q for q in quantities if q.get("kind") == "push"]
    others = [q for q in quantities if q.get("kind") in ("ramp", "stairs")]

    fig = plt.figure(figsize=(11, 6.5))
    panel(fig.add_subplot(1, 2, 1, projection="polar"), speeds, "heading_deg",
          "walking speed by heading (0 = forwards, 90 = left)", "km/h")
    panel(fig.add_subplot(1, 2, 2, projection="polar"), pushes, "force_direction_deg",
          "push impulse by direction (0.1 s on the torso)", "N s")
    lines = []
    for q in others:
        fail = q.get("first_fail")
        binding = (q.get("binding") or {}).get("criterion", "")
        lines.append("%s: largest pass %.3g %s%s" % (
            q["name"], q["largest_pass"], q["unit"],
            "" if fail is None else ", first fail %.3g (%s)" % (fail, binding)))
    title = "envelope of %s (%d probes per quantity)" % (doc.get("base_name", "?"),
                                                         doc.get("iterations", 0))
    fig.suptitle(title)
    if lines:
        fig.text(0.5, 0.02, "\n".join(lines), ha="center", va="bottom", fontsize=9,
                 family="monospace")
    fig.subplots_adjust(bottom=0.08 + 0.03 * len(lines), wspace=0.35)
    fig.savefig(args.out, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
