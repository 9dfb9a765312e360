#!/usr/bin/env python3
"""Cost of a mission against its size, measured in this one script run.

For each size (SNs = area.split squared, GNs = gn.count) it runs `covernet sim`
and lockstep `covernet run` on the same scenario, checks run == sim (mscr.csv
byte for byte), and reports: processes, start-up (spawn to every agent ready),
executed steps/s after start-up (shutdown included), wall time of run and sim, peak RSS per
process (mean and max over the agent processes), and CPU per executed step
(user + system of every process of the run). Writes a Markdown table to stdout
and an SVG plot (cost against SNs, log-log) to --plot.

Runs everything in a private network namespace (tests/integration/netns_run.sh).
With --baseline DIR (a build of another commit) each size is run with both
builds back to back, and the table gets a row per build: compare them as
ratios within the one script run.

usage: swarm_cost.py [--build DIR] [--baseline DIR] [--sizes 2:1,4:1,8:1,8:4] [--base SCENARIO]
                     [--plot FILE.svg]
"""
import argparse
import datetime
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--baseline", default=None, help="a second build to compare with, run back to back")
    p.add_argument("--sizes", default="2:1,4:1,8:1", help="split:gn_count,... (SNs = split^2)")
    p.add_argument("--base", default=os.path.join(ROOT, "deploy", "scenarios", "area-xy-mobile.yaml"))
    p.add_argument("--limit", type=float, default=None, help="time.limit [s] for every size")
    p.add_argument("--plot", default=None)
    p.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)
    return p.parse_args()


def scenario_for(base, split, gns, limit, path):
    """The base scenario with area.split, gn.count (when > 1) and time.limit replaced."""
    text = open(base).read()
    text = re.sub(r"(?m)^(\s+split:\s*)\d+", lambda m: m.group(1) + str(split), text)
    text = re.sub(r"(?m)^name:.*$", "name: swarm-%dsn-%dgn" % (split * split, gns), text)
    if limit is not None:
        text = re.sub(r"(?m)^(\s+limit:\s*)[0-9.]+", lambda m: m.group(1) + str(limit), text)
    if gns > 1:
        text = re.sub(r"(?m)^gn:\n", "gn:\n  count: %d\n" % gns, text)
    with open(path, "w") as f:
        f.write(text)


class RssSampler(threading.Thread):
    """Peak RSS (VmHWM) of every covernet-* process, sampled until stopped."""

    def __init__(self):
        super().__init__(daemon=True)
        self.peak_kib = {}
        self.stop = threading.Event()

    def run(self):
        while not self.stop.wait(0.25):
            for pid in os.listdir("/proc"):
                if not pid.isdigit():
                    continue
                try:
                    with open("/proc/%s/status" % pid) as f:
                        status = f.read()
                except OSError:
                    continue
                name = re.search(r"^Name:\s*(\S+)", status, re.M)
                hwm = re.search(r"^VmHWM:\s*(\d+)", status, re.M)
                if name and hwm and name.group(1).startswith("covernet-"):
                    self.peak_kib[pid] = max(self.peak_kib.get(pid, 0), int(hwm.group(1)))


def last_ready(logs, launched):
    """Start-up: from launch to the last agent's "ready" line (every build's agents log it)."""
    latest = None
    for name in os.listdir(logs):
        with open(os.path.join(logs, name), errors="replace") as f:
            for line in f:
                m = re.match(r"\[(\d\d:\d\d:\d\d\.\d+)\] \[info\] .*: ready, waiting for the clock", line)
                if m:
                    t = datetime.datetime.combine(launched.date(), datetime.datetime.strptime(m.group(1),
                                                                                            "%H:%M:%S.%f").time())
                    latest = t if latest is None or t > latest else latest
                    break
    return (latest - launched).total_seconds() if latest else float("nan")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def measure(build, scenario, work, tag):
    covernet = os.path.join(build, "bin", "covernet")
    sim_out, run_out = os.path.join(work, "sim-" + tag), os.path.join(work, "run-" + tag)
    t0 = time.monotonic()
    subprocess.run([covernet, "sim", scenario, "--out", sim_out, "-q"], check=True, stdout=subprocess.DEVNULL)
    sim_wall = time.monotonic() - t0
    sampler = RssSampler()
    sampler.start()
    cpu0 = children_cpu()
    launched = datetime.datetime.now()
    t0 = time.monotonic()
    run = subprocess.run([covernet, "run", scenario, "--out", run_out, "--no-dashboard"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    run_wall = time.monotonic() - t0
    cpu = children_cpu() - cpu0
    sampler.stop.set()
    sampler.join()
    if run.returncode != 0:
        sys.exit("covernet run failed for %s:\n%s" % (tag, run.stderr[-3000:]))
    same = open(os.path.join(sim_out, "mscr.csv"), "rb").read() == open(os.path.join(run_out, "mscr.csv"), "rb").read()
    startup = last_ready(os.path.join(run_out, "logs"), launched)
    summary = json.load(open(os.path.join(run_out, "summary.json")))
    steps = summary["steps_executed"]
    peaks = [kib / 1024.0 for kib in sampler.peak_kib.values()]
    # The clock logs liveliness losses on stdout (and false ones regained on stderr).
    lost = len(re.findall(r"liveliness of \S+ lost", run.stdout + run.stderr))
    return {
        "tag": tag, "processes": summary["processes"] + 1, "run_equals_sim": same,
        "startup_s": startup,
        "steps": steps,
        # After start-up, shutdown included: the same measure for every build.
        "steps_per_s": steps / (run_wall - startup) if run_wall > startup else float("nan"),
        "run_wall_s": run_wall, "sim_wall_s": sim_wall,
        "rss_mean_mib": sum(peaks) / len(peaks) if peaks else float("nan"),
        "rss_max_mib": max(peaks) if peaks else float("nan"),
        "cpu_ms_per_step": 1000.0 * cpu / steps if steps else float("nan"),
        "liveliness_messages": lost,
        "delivered": summary.get("delivered"), "generated": summary.get("generated"),
    }


def table(rows):
    out = ["| build | SNs | GNs | processes | start-up [s] | executed steps | steps/s | run wall [s] | sim wall [s] | run / sim "
           "| RSS per process mean / max [MiB] | CPU per step [ms] | run == sim | liveliness warnings |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|---:|"]
    for r in rows:
        out.append("| %s | %d | %d | %d | %.2f | %d | %.0f | %.2f | %.2f | %.0f | %.1f / %.1f | %.2f | %s | %d |" % (
            r["build"], r["sns"], r["gns"], r["processes"], r["startup_s"], r["steps"], r["steps_per_s"], r["run_wall_s"],
            r["sim_wall_s"], r["run_wall_s"] / r["sim_wall_s"], r["rss_mean_mib"], r["rss_max_mib"],
            r["cpu_ms_per_step"], "yes" if r["run_equals_sim"] else "NO", r["liveliness_messages"]))
    return "\n".join(out)


def plot(rows, path):
    """Log-log lines of start-up, run wall and CPU per step against SNs."""
    import math
    series = [("start-up [s]", "startup_s", "#1f77b4"), ("run wall [s]", "run_wall_s", "#d62728"),
              ("CPU per step [ms]", "cpu_ms_per_step", "#2ca02c"), ("sim wall [s]", "sim_wall_s", "#7f7f7f")]
    rows = [r for r in rows if r["build"] == "this" and r["gns"] == 1] or rows
    xs = [r["sns"] for r in rows]
    ys = [r[k] for _, k, _ in series for r in rows if r[k] > 0]
    if len(xs) < 2 or not ys:
        return
    w, h, m = 640, 400, 60
    lx0, lx1 = math.log10(min(xs)), math.log10(max(xs))
    ly0, ly1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    X = lambda x: m + (math.log10(x) - lx0) / (lx1 - lx0) * (w - 2 * m)
    Y = lambda y: h - m - (math.log10(y) - ly0) / (ly1 - ly0) * (h - 2 * m)
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
           'font-size="12">' % (w, h), '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="20" font-size="14">Cost of a lockstep run against its size (log-log)</text>' % m]
    for e in range(int(ly0), int(ly1) + 1):
        svg.append('<line x1="%d" x2="%d" y1="%.1f" y2="%.1f" stroke="#ddd"/>' % (m, w - m, Y(10 ** e), Y(10 ** e)))
        svg.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>' % (m - 5, Y(10 ** e) + 4, 10 ** e))
    for x in xs:
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (X(x), h - m + 16, x))
    svg.append('<text x="%d" y="%d" text-anchor="middle">SNs</text>' % (w // 2, h - m + 34))
    for i, (label, key, colour) in enumerate(series):
        pts = [(X(r["sns"]), Y(r[key])) for r in rows if r[key] > 0]
        svg.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (
            colour, " ".join("%.1f,%.1f" % p for p in pts)))
        svg.append('<text x="%d" y="%d" fill="%s">%s</text>' % (w - m - 130, m + 16 * i, colour, label))
    svg.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(svg) + "\n")


def main():
    a = parse_args()
    if not a.inside:
        argv = [os.path.join(ROOT, "tests", "integration", "netns_run.sh"), sys.executable,
                os.path.abspath(__file__), "--inside"] + sys.argv[1:]
        os.execv(argv[0], argv)
    build = os.path.abspath(a.build)
    work = tempfile.mkdtemp(prefix="swarm-cost-")
    try:
        rows = []
        for size in a.sizes.split(","):
            split, gns = (int(v) for v in size.split(":"))
            tag = "%dsn-%dgn" % (split * split, gns)
            scenario = os.path.join(work, tag + ".yaml")
            scenario_for(a.base, split, gns, a.limit, scenario)
            builds = [("this", build)] + ([("baseline", os.path.abspath(a.baseline))] if a.baseline else [])
            for label, b in builds:
                print("measuring %s with %s ..." % (tag, label), file=sys.stderr, flush=True)
                r = measure(b, scenario, work, tag + "-" + label)
                r.update(sns=split * split, gns=gns, build=label)
                rows.append(r)
                print(json.dumps(r), file=sys.stderr, flush=True)
        print(table(rows))
        if a.plot:
            plot(rows, a.plot)
        if not all(r["run_equals_sim"] for r in rows):
            sys.exit("run != sim for at least one size")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
