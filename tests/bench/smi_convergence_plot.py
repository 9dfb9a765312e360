#!/usr/bin/env python3
"""Plot of the SMI expectation's convergence study (docs/reproduction.md).

Reads the summary.csv that smi_convergence.py writes and draws, per paper
setting, SMI - MI against the sensor count for each rule, with the paired
standard error as a bar: a plain SVG, no plotting library needed.

usage: smi_convergence_plot.py SUMMARY_CSV OUT_SVG
"""
import csv
import sys

COLOURS = {"gh7": "#d62728", "gh11": "#1f77b4", "gh15": "#2ca02c", "gh21": "#9467bd",
           "gh33": "#ff7f0e", "lat144": "#17becf", "lat1597": "#000000", "lat1597s1": "#8c564b",
           "lat4181": "#000000"}


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1])))
    settings = list(dict.fromkeys(r["alpha"] for r in rows))
    rules = list(dict.fromkeys(r["rule"] for r in rows))
    counts = sorted({int(r["sensors"]) for r in rows})
    lo = min(float(r["smi_minus_mi"]) - float(r["se_mi"]) for r in rows)
    hi = max(float(r["smi_minus_mi"]) + float(r["se_mi"]) for r in rows)
    lo, hi = min(lo, -0.05), hi + 0.02
    pw, ph, m, top = 420, 300, 55, 40
    w, h = m + len(settings) * (pw + m), top + ph + 70
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
           'font-size="12">' % (w, h), '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="20" font-size="14">SMI - MI (mean cumulative delta, 1,000 paired trials, '
           'bars: paired s.e.) per quadrature rule</text>' % m]
    for s, alpha in enumerate(settings):
        x0 = m + s * (pw + m)
        sx = lambda k: x0 + (k - counts[0] + 0.5) * pw / len(counts)
        sy = lambda v: top + ph - (v - lo) / (hi - lo) * ph
        svg.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#888"/>' % (x0, top, pw, ph))
        svg.append('<text x="%d" y="%d">(alpha_x, alpha_y) = (%s)</text>' % (x0 + 5, top + 15, alpha))
        tick = 0.1 if hi - lo > 0.3 else 0.05
        v = round(lo / tick) * tick
        while v <= hi:
            svg.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="%s"/>'
                       % (x0, x0 + pw, sy(v), sy(v), "#000" if abs(v) < 1e-9 else "#eee"))
            svg.append('<text x="%d" y="%.1f" text-anchor="end">%+.2f</text>' % (x0 - 4, sy(v) + 4, v))
            v += tick
        for k in counts:
            svg.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (sx(k), top + ph + 15, k))
        svg.append('<text x="%d" y="%d" text-anchor="middle">sensors</text>' % (x0 + pw / 2, top + ph + 30))
        for i, rule in enumerate(rules):
            pts = [r for r in rows if r["alpha"] == alpha and r["rule"] == rule]
            off = (i - (len(rules) - 1) / 2) * 4
            colour = COLOURS.get(rule, "#777")
            line = " ".join("%.1f,%.1f" % (sx(int(r["sensors"])) + off, sy(float(r["smi_minus_mi"]))) for r in pts)
            dash = ' stroke-dasharray="4,3"' if rule.startswith("lat") else ""
            svg.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="1.5"%s/>' % (line, colour, dash))
            for r in pts:
                x, d, e = sx(int(r["sensors"])) + off, float(r["smi_minus_mi"]), float(r["se_mi"])
                svg.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="%s"/>'
                           % (x, x, sy(d - e), sy(d + e), colour))
    for i, rule in enumerate(rules):
        x = m + i * 95
        colour = COLOURS.get(rule, "#777")
        svg.append('<line x1="%d" x2="%d" y1="%d" y2="%d" stroke="%s" stroke-width="2"/>'
                   % (x, x + 20, h - 15, h - 15, colour))
        name = rule.replace("gh", "GH ").replace("lat", "lattice ")
        svg.append('<text x="%d" y="%d">%s</text>' % (x + 25, h - 11, name))
    svg.append("</svg>")
    open(sys.argv[2], "w").write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
