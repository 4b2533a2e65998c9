#!/usr/bin/env python3
"""Plot frame cost against tree count, with and without LOD, from `seedwood bench --json` output.

usage: /usr/bin/python3 tools/plot_perf.py BENCH.json -o docs/img/perf_frame_cost.png
Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench", help="output of seedwood bench --json")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    args = ap.parse_args()
    with open(args.bench) as f:
        b = json.load(f)
    p = b["plot"]
    trees, lod, cull, nolod = p["trees"], p["withLodMs"], p["cullingOnlyMs"], p["withoutLodMs"]

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    series = [
        (nolod, "#b5523b", "without LOD (every tree at full detail, every depth animated)", "{:.0f} ms"),
        (cull, "#c9a227", "culling only (visible trees at full detail)", "{:.0f} ms"),
        (lod, "#2f6f4f", f"with LOD (budget {b['budget']:,} triangles)", "{:.1f} ms"),
    ]
    for ys, color, label, fmt in series:
        xs = trees[: len(ys)]  # without LOD stops where its mesh would not fit in memory
        ax.plot(xs, ys, "o-", color=color, label=label)
        for x, y in zip(xs, ys):
            ax.annotate(fmt.format(y), (x, y), textcoords="offset points", xytext=(6, -4), fontsize=8)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks(trees)
    ax.set_xticklabels([f"{t:,}" for t in trees])
    ax.set_xlabel("trees in the forest (forest256 tiled with new seeds)")
    ax.set_ylabel("CPU ms per frame (median over the walk)")
    ax.set_title(f"seedwood bench: camera walk, {b['threads']} threads")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="center right")
    fig.tight_layout()
    fig.savefig(args.output)


if __name__ == "__main__":
    main()
