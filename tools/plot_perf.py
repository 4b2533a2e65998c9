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
    trees, lod, nolod = p["trees"], p["withLodMs"], p["withoutLodMs"]

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    ax.plot(trees, nolod, "o-", color="#b5523b", label="without LOD (full detail, every depth animated)")
    ax.plot(trees, lod, "o-", color="#2f6f4f", label=f"with LOD (budget {b['budget']:,} triangles)")
    for x, y in zip(trees, nolod):
        ax.annotate(f"{y:.0f} ms", (x, y), textcoords="offset points", xytext=(6, -4), fontsize=8)
    for x, y in zip(trees, lod):
        ax.annotate(f"{y:.1f} ms", (x, y), textcoords="offset points", xytext=(6, -4), fontsize=8)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks(trees)
    ax.set_xticklabels([f"{t:,}" for t in trees])
    ax.set_xlabel("trees in the forest (forest256 tiled with new seeds)")
    ax.set_ylabel("CPU ms per frame (median over the walk)")
    ax.set_title(f"seedwood bench: camera walk, {b['threads']} threads")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.output)


if __name__ == "__main__":
    main()
