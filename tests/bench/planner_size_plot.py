#!/usr/bin/env python3
"""Log-log plot of planner CPU time against size (docs/BENCHMARKS.md, issue 19).

usage: planner_size_plot.py tests/bench/planner_size.csv docs/planner_size.svg
Rows: series,size,cpu_s (points for the rope planner, candidates for MI);
lines starting with # are comments. Plain SVG, no plotting library needed.
"""
import csv
import math
import sys

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith("#"))][1:]
    series = list(dict.fromkeys(r[0] for r in rows))
    xs = [math.log10(float(r[1])) for r in rows]
    ys = [math.log10(float(r[2])) for r in rows]
    x0, x1, y0, y1 = math.floor(min(xs)), math.ceil(max(xs)), math.floor(min(ys)), math.ceil(max(ys))
    # The legend under the plot gets one line per series.
    w, m, top, ph = 640, 60, 40, 250
    h = top + ph + 60 + 14 * len(series)
    pw = w - 2 * m
    sx = lambda v: m + (math.log10(v) - x0) / (x1 - x0) * pw
    sy = lambda v: top + ph - (math.log10(v) - y0) / (y1 - y0) * ph
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
           'font-size="12">' % (w, h), '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="20" font-size="14">Planner CPU time against size (log-log)</text>' % m,
           '<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#888"/>' % (m, top, pw, ph)]
    for e in range(y0, y1 + 1):
        y = sy(10 ** e)
        svg.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="#eee"/>' % (m, m + pw, y, y))
        svg.append('<text x="%d" y="%.1f" text-anchor="end">1e%d s</text>' % (m - 4, y + 4, e))
    for e in range(x0, x1 + 1):
        x = sx(10 ** e)
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">1e%d</text>' % (x, top + ph + 15, e))
    svg.append('<text x="%d" y="%d" text-anchor="middle">points (ropes) / candidates (MI)</text>'
               % (m + pw / 2, top + ph + 32))
    for i, name in enumerate(series):
        c = COLOURS[i % len(COLOURS)]
        pts = [(float(r[1]), float(r[2])) for r in rows if r[0] == name]
        svg.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="1.5"/>'
                   % (" ".join("%.1f,%.1f" % (sx(a), sy(b)) for a, b in pts), c))
        for a, b in pts:
            svg.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (sx(a), sy(b), c))
        ly = top + ph + 50 + 14 * i
        svg.append('<line x1="%d" x2="%d" y1="%d" y2="%d" stroke="%s" stroke-width="2"/>' % (m, m + 20, ly, ly, c))
        svg.append('<text x="%d" y="%d">%s</text>' % (m + 25, ly + 4, name))
    svg.append("</svg>")
    open(sys.argv[2], "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
