#!/usr/bin/env python3
"""Plot a forest's runtime memory against its tree count from `seedwood bench --memory --json` outputs, as SVG.

usage: python3 tools/plot_memory.py BOUNDED.json [--unbounded UNBOUNDED.json] -o docs/img/memory_trees.svg
BOUNDED.json: `seedwood bench --memory --json`; UNBOUNDED.json: the same with --unbounded (every tree keeps
its skeleton and caches). Standard library only; log-log axes.
"""
import argparse
import json
import math

MB = 1024.0 * 1024.0
W, H = 720, 520
LEFT, RIGHT, TOP, BOTTOM = 80, 24, 120, 64
LEGEND = 40  # the legend rows start here, above the plot area, so that no value label runs into them


def rows(path):
    with open(path) as f:
        b = json.load(f)
    out = []
    for r in b["scaling"]:
        m = r["withLod"]["memory"]
        out.append((r["trees"], m["peakBytes"] / MB, m["rssPeakBytes"] / MB))
    return b, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bounded", help="output of seedwood bench --memory --json")
    ap.add_argument("--unbounded", help="output of seedwood bench --memory --unbounded --json")
    ap.add_argument("-o", "--output", required=True, help="SVG to write")
    args = ap.parse_args()

    b, bounded = rows(args.bounded)
    unbounded = rows(args.unbounded)[1] if args.unbounded else []
    trees = sorted({t for t, _, _ in bounded + unbounded})
    values = [v for _, p, r in bounded + unbounded for v in (p, r) if v > 0] + [64, 512]
    x0, x1 = math.log2(trees[0]) - 0.3, math.log2(trees[-1]) + 0.3
    y0, y1 = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))

    def px(t):
        return LEFT + (math.log2(t) - x0) / (x1 - x0) * (W - LEFT - RIGHT)

    def py(mb):
        return H - BOTTOM - (math.log10(mb) - y0) / (y1 - y0) * (H - TOP - BOTTOM)

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    m = b["memorySettings"]
    svg.append(f'<text x="{W / 2}" y="20" text-anchor="middle" font-size="13">seedwood bench --memory: runtime memory '
               f'of the walk (peak), budget {b["budget"]:,} triangles</text>')
    for e in range(y0, y1 + 1):
        for k in (1, 2, 5):
            v = k * 10 ** e
            if v < 10 ** y0 or v > 10 ** y1:
                continue
            y = py(v)
            svg.append(f'<line x1="{LEFT}" x2="{W - RIGHT}" y1="{y:.1f}" y2="{y:.1f}" stroke="#ddd"/>')
            svg.append(f'<text x="{LEFT - 6}" y="{y + 4:.1f}" text-anchor="end">{v:,} MB</text>')
    for t in trees:
        x = px(t)
        svg.append(f'<line x1="{x:.1f}" x2="{x:.1f}" y1="{TOP}" y2="{H - BOTTOM}" stroke="#ddd"/>')
        svg.append(f'<text x="{x:.1f}" y="{H - BOTTOM + 16}" text-anchor="middle">{t:,}</text>')
    svg.append(f'<text x="{(LEFT + W - RIGHT) / 2}" y="{H - 20}" text-anchor="middle">trees in the forest '
               f'(forest256 tiled with new seeds)</text>')

    def series(points, color, dash, label, row, annotate):
        d = " ".join(f"{'M' if i == 0 else 'L'}{px(t):.1f},{py(v):.1f}" for i, (t, v) in enumerate(points))
        svg.append(f'<path d="{d}" fill="none" stroke="{color}" stroke-width="2" stroke-dasharray="{dash}"/>')
        for t, v in points:
            svg.append(f'<circle cx="{px(t):.1f}" cy="{py(v):.1f}" r="3.5" fill="{color}"/>')
            if annotate:
                svg.append(f'<text x="{px(t) + 6:.1f}" y="{py(v) - 6:.1f}" fill="{color}">{v:,.0f} MB</text>')
        y = LEGEND + 16 * row
        svg.append(f'<line x1="{LEFT + 12}" x2="{LEFT + 36}" y1="{y}" y2="{y}" stroke="{color}" stroke-width="2" '
                   f'stroke-dasharray="{dash}"/>')
        svg.append(f'<text x="{LEFT + 42}" y="{y + 4}">{label}</text>')

    row = 0
    if unbounded:
        series([(t, p) for t, p, _ in unbounded], "#b5523b", "none", "every tree kept: accounted peak", row, True)
        series([(t, r) for t, _, r in unbounded], "#b5523b", "4 3", "every tree kept: process RSS peak", row + 1, False)
        row += 2
    series([(t, p) for t, p, _ in bounded], "#2f6f4f", "none",
           f"bounded by the view (idle {m['idleBytes'] / MB:.0f} MB, leaf caches {m['leafCacheBytes'] / MB:.0f} MB): "
           "accounted peak", row, True)
    series([(t, r) for t, _, r in bounded], "#2f6f4f", "4 3", "bounded: process RSS peak", row + 1, False)
    for t, v in ((256, 64), (4096, 512)):
        svg.append(f'<rect x="{px(t) - 5:.1f}" y="{py(v) - 5:.1f}" width="10" height="10" fill="none" stroke="#333"/>')
    y = LEGEND + 16 * (row + 2)
    svg.append(f'<rect x="{LEFT + 19}" y="{y - 5}" width="10" height="10" fill="none" stroke="#333"/>')
    svg.append(f'<text x="{LEFT + 42}" y="{y + 4}">targets: 64 MB at 256 trees, 512 MB at 4,096</text>')
    svg.append("</svg>")
    with open(args.output, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
