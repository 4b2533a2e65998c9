#!/usr/bin/env python3
"""Plot a forest's runtime memory against its tree count from `seedwood bench --memory --json` outputs.

usage: /usr/bin/python3 tools/plot_memory.py BOUNDED.json [--unbounded UNBOUNDED.json] -o docs/img/memory_trees.png
BOUNDED.json: `seedwood bench --memory --json`; UNBOUNDED.json: the same with --unbounded (every tree keeps
its skeleton and caches). Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MB = 1024.0 * 1024.0


def series(path):
    with open(path) as f:
        b = json.load(f)
    rows = b["scaling"]
    trees = [r["trees"] for r in rows]
    peak = [r["withLod"]["memory"]["peakBytes"] / MB for r in rows]
    rss = [r["withLod"]["memory"]["rssPeakBytes"] / MB for r in rows]
    return b, trees, peak, rss


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bounded", help="output of seedwood bench --memory --json")
    ap.add_argument("--unbounded", help="output of seedwood bench --memory --unbounded --json")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    args = ap.parse_args()

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    b, trees, peak, rss = series(args.bounded)
    all_trees = list(trees)
    if args.unbounded:
        _, ut, upeak, urss = series(args.unbounded)
        ax.plot(ut, upeak, "o-", color="#b5523b", label="every tree kept (accounted peak)")
        ax.plot(ut, urss, "x--", color="#b5523b", alpha=0.6, label="every tree kept (process RSS peak)")
        for x, y in zip(ut, upeak):
            ax.annotate(f"{y:,.0f} MB", (x, y), textcoords="offset points", xytext=(6, 2), fontsize=8)
        all_trees = sorted(set(all_trees) | set(ut))
    m = b["memorySettings"]
    ax.plot(trees, peak, "o-", color="#2f6f4f",
            label=f"bounded by the view (idle {m['idleBytes'] / MB:.0f} MB, leaf caches {m['leafCacheBytes'] / MB:.0f} MB)")
    ax.plot(trees, rss, "x--", color="#2f6f4f", alpha=0.6, label="bounded (process RSS peak)")
    for x, y in zip(trees, peak):
        ax.annotate(f"{y:,.0f} MB", (x, y), textcoords="offset points", xytext=(6, -10), fontsize=8)
    ax.plot([256, 4096], [64, 512], "s", color="#444444", mfc="none", ms=9, label="targets: 64 MB (256), 512 MB (4,096)")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks(all_trees)
    ax.set_xticklabels([f"{t:,}" for t in all_trees])
    ax.set_xlabel("trees in the forest (forest256 tiled with new seeds)")
    ax.set_ylabel("runtime memory of the walk, MB (peak)")
    ax.set_title(f"seedwood bench --memory: camera walk, budget {b['budget']:,} triangles, {b['threads']} threads")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.output)


if __name__ == "__main__":
    main()
