#!/usr/bin/env python3
"""Plot one branch of a `seedwood simulate --trace` CSV: its two joint angles (deviation from rest),
the same branch in the forest without grabs (dashed), and the animation mode as a shaded band.

usage: python3 tools/plot_trace.py TRACE.csv [--tree T] [--branch B] [--title TEXT] -o OUT.png
Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODE_COLOURS = {"fixed": "#dddddd", "procedural": "#ffffff", "physical": "#f4c7a1", "blending": "#bcd9ee"}


def read(path, tree, branch):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if int(r["tree"]) == tree and int(r["branch"]) == branch:
                rows.append(r)
    if not rows:
        sys.exit(f"{path}: no rows for tree {tree} branch {branch}")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trace")
    ap.add_argument("--tree", type=int, default=0)
    ap.add_argument("--branch", type=int, default=0)
    ap.add_argument("--title", default="")
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args()
    rows = read(args.trace, args.tree, args.branch)
    t = [float(r["time"]) for r in rows]
    series = {
        "θ − θ0": [float(r["theta"]) - float(r["theta_rest"]) for r in rows],
        "φ − φ0": [float(r["phi"]) - float(r["phi_rest"]) for r in rows],
    }
    free = {
        "θ − θ0": [float(r["theta_free"]) - float(r["theta_rest"]) for r in rows],
        "φ − φ0": [float(r["phi_free"]) - float(r["phi_rest"]) for r in rows],
    }
    records = [int(r["records"]) for r in rows]

    fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 5.2), sharex=True, gridspec_kw={"height_ratios": [4, 1]})
    # Mode bands.
    start = 0
    for i in range(1, len(rows) + 1):
        if i == len(rows) or rows[i]["mode"] != rows[start]["mode"]:
            end = t[i] if i < len(rows) else t[-1]
            ax.axvspan(t[start], end, color=MODE_COLOURS.get(rows[start]["mode"], "#ffffff"), lw=0, zorder=0)
            start = i
    for (name, values), colour in zip(series.items(), ["#c0392b", "#2c3e50"]):
        ax.plot(t, values, color=colour, lw=1.4, label=name)
        ax.plot(t, free[name], color=colour, lw=0.9, ls="--", alpha=0.7, label=name + " without the grab")
    ax.set_ylabel("rad")
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    for mode, colour in MODE_COLOURS.items():
        if any(r["mode"] == mode for r in rows):
            handles.append(plt.Rectangle((0, 0), 1, 1, color=colour, ec="#999999"))
            labels.append(mode)
    ax.legend(handles, labels, fontsize=8, ncol=3, loc="upper right")
    depth = rows[0]["depth"]
    ax.set_title(args.title or f"tree {args.tree}, branch {args.branch} (depth {depth})")
    axr.step(t, records, where="post", color="#7f8c8d")
    axr.set_ylabel("records")
    axr.set_xlabel("time (s)")
    axr.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)


if __name__ == "__main__":
    main()
