#!/usr/bin/env python3
"""Convergence study of SMI's expectation (docs/scatter.md, "Expectation").

Runs `covernet plan-scatter` for each rule (Gauss-Hermite n x n, and the
shifted Fibonacci lattice) on the same seed and trials, so every run sees the
same landing draws, and compares each rule's Fig. 5 table with the most
accurate rule's trial by trial: the paired difference of SMI's mean
cumulative delta and its standard error at every sensor count. Prints one
markdown table per setting; the chosen default is the cheapest rule whose
table is within one paired s.e. of the reference at every count.

usage: smi_convergence.py COVERNET OUT_DIR [--trials 1000] [--threads 0]
       [--rules gh7,gh11,gh15,gh21,gh33,lat4181s1,lat4181] [--reference lat4181]
       [--settings 0.3,0.2:0.4,0.4] [--reuse]

--reuse keeps a rule's earlier run in OUT_DIR (its trials.csv and wall.txt)
instead of running it again. OUT_DIR/summary.csv gets one row per setting,
rule and sensor count (the plot's data, docs/reproduction.md).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import time

SETTINGS = [("0.3,0.2", "0.3-0.2"), ("0.4,0.4", "0.4-0.4")]


def rule_flags(rule):
    if rule.startswith("gh"):
        return ["--quadrature", rule[2:]], int(rule[2:]) ** 2
    if rule.startswith("lat"):
        size, _, shift = rule[3:].partition("s")
        return ["--lattice", size, "--lattice-shift", shift or "0"], int(size)
    raise SystemExit(f"smi_convergence: unknown rule {rule!r} (ghN or latN[sK])")


def read_trials(path):
    values = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            values.setdefault(row["method"], {})[(int(row["trial"]), int(row["sensors"]))] = float(
                row["cumulative_delta"])
    return values


def paired(a, b, keys):
    d = [a[k] - b[k] for k in keys]
    n = len(d)
    mean = sum(d) / n
    var = sum((x - mean) ** 2 for x in d) / (n - 1) if n > 1 else 0.0
    return mean, math.sqrt(var / n)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("covernet")
    p.add_argument("out")
    p.add_argument("--trials", type=int, default=1000)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--sensors", type=int, default=12)
    p.add_argument("--rules", default="gh7,gh11,gh15,gh21,gh33,lat4181s1,lat4181")
    p.add_argument("--reference", default="lat4181")
    p.add_argument("--settings", default=":".join(alpha for alpha, _ in SETTINGS))
    p.add_argument("--reuse", action="store_true")
    a = p.parse_args()
    settings = [(alpha, alpha.replace(",", "-")) for alpha in a.settings.split(":")]
    summary = open(os.path.join(a.out, "summary.csv"), "a")
    if summary.tell() == 0:
        summary.write("alpha,rule,nodes,sensors,smi,mi,smi_minus_mi,se_mi,smi_minus_ref,se_ref\n")
    rules = a.rules.split(",")
    if a.reference not in rules:
        raise SystemExit("smi_convergence: the reference must be one of the rules")
    for alpha, tag in settings:
        runs, wall = {}, {}
        for rule in rules:
            flags, _ = rule_flags(rule)
            out = os.path.join(a.out, f"{tag}-{rule}")
            wall_file = os.path.join(out, "wall.txt")
            if a.reuse and os.path.exists(os.path.join(out, "trials.csv")):
                wall[rule] = float(open(wall_file).read()) if os.path.exists(wall_file) else math.nan
            else:
                started = time.monotonic()
                subprocess.run([a.covernet, "plan-scatter", "--alpha", alpha, "--sensors", str(a.sensors),
                                "--trials", str(a.trials), "--seed", "1", "--threads", str(a.threads),
                                "--out", out] + flags, check=True, stdout=subprocess.DEVNULL)
                wall[rule] = time.monotonic() - started
                with open(wall_file, "w") as f:
                    f.write(f"{wall[rule]:.1f}\n")
            runs[rule] = read_trials(os.path.join(out, "trials.csv"))
            print(f"# {alpha} {rule}: {wall[rule]:.1f} s", file=sys.stderr, flush=True)
        ref = runs[a.reference]["smi"]
        counts = range(1, a.sensors + 1)
        print(f"\n(alpha_x, alpha_y) = ({alpha}), {a.trials} trials, seed 1, reference {a.reference}\n")
        print("| rule | nodes/target | wall s | SMI at 12 | SMI - MI at 12 (paired s.e.) "
              "| max over counts of abs(SMI - ref) / paired s.e. | counts with SMI - MI > 2 s.e. |")
        print("|---|---:|---:|---:|---:|---:|---:|")
        for rule in rules:
            smi, mi = runs[rule]["smi"], runs[rule]["mi"]
            worst = 0.0
            above = 0
            for k in counts:
                keys = [(t, k) for t in range(a.trials)]
                d, se = paired(smi, ref, keys)
                if rule != a.reference:
                    worst = max(worst, abs(d) / se if se > 0 else (0.0 if d == 0 else math.inf))
                dm, sm = paired(smi, mi, keys)
                above += dm > 2 * sm
            keys = [(t, a.sensors) for t in range(a.trials)]
            mean = sum(smi[k] for k in keys) / a.trials
            dm, sm = paired(smi, mi, keys)
            print(f"| {rule} | {rule_flags(rule)[1]} | {wall[rule]:.1f} | {mean:.4f} | {dm:+.4f} ({sm:.4f}) "
                  f"| {'-' if rule == a.reference else f'{worst:.2f}'} | {above} of {a.sensors} |")
        for rule in rules:
            smi, mi = runs[rule]["smi"], runs[rule]["mi"]
            for k in counts:
                keys = [(t, k) for t in range(a.trials)]
                dm, sm = paired(smi, mi, keys)
                dr, sr = paired(smi, ref, keys)
                summary.write(f"\"{alpha}\",{rule},{rule_flags(rule)[1]},{k},"
                              f"{sum(smi[x] for x in keys) / a.trials:.6f},{sum(mi[x] for x in keys) / a.trials:.6f},"
                              f"{dm:.6f},{sm:.6f},{dr:.6f},{sr:.6f}\n")
        summary.flush()
        print("\nper count, SMI - MI (paired s.e.):\n")
        print("| rule | " + " | ".join(str(k) for k in counts) + " |")
        print("|---|" + "---:|" * a.sensors)
        for rule in rules:
            smi, mi = runs[rule]["smi"], runs[rule]["mi"]
            cells = []
            for k in counts:
                dm, sm = paired(smi, mi, [(t, k) for t in range(a.trials)])
                cells.append(f"{dm:+.3f} ({sm:.3f})")
            print(f"| {rule} | " + " | ".join(cells) + " |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
