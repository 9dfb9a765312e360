#!/usr/bin/env python3
"""Reliability control traffic against mission size, counted on the wire.

Runs lockstep `covernet run --netns --discovery server` (every process in its
own namespace, all DDS traffic UDP across one bridge), counts every RTPS
submessage crossing the bridge with rtps_census.py, and reports per executed
step: DATA, HEARTBEAT and ACKNACK submessages, and how many host pairs
exchanged any HEARTBEAT at all (matched reliable pairs show up as such). SN-SN
pairs are counted apart: an SN never sends an SN anything, so under a layout
that matches only agents that exchange envelopes they carry nothing.
With --baseline DIR a second build runs the same sizes back to back.
Needs root (namespaces, a raw socket); runs inside netns_run.sh.

usage: swarm_control_traffic.py [--build DIR] [--baseline DIR] [--splits 2,4]
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def scenario_for(split, path):
    text = open(os.path.join(ROOT, "deploy", "scenarios", "area-xy-mobile.yaml")).read()
    text = re.sub(r"(?m)^(\s+split:\s*)\d+", lambda m: m.group(1) + str(split), text)
    with open(path, "w") as f:
        f.write(text)


def switch_namespace(pid, deadline):
    while time.monotonic() < deadline:
        names = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split()
        if "covernet-%d-switch" % pid in names:
            return "covernet-%d-switch" % pid
        time.sleep(0.05)
    sys.exit("no switch namespace of launcher %d" % pid)


def census_of_run(build, scenario, work, tag):
    out = os.path.join(work, tag)
    launcher = subprocess.Popen([os.path.join(build, "bin", "covernet"), "run", scenario, "--out", out, "--netns",
                                 "--discovery", "server", "--no-dashboard", "-q"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    ns = switch_namespace(launcher.pid, time.monotonic() + 60)
    census_file = os.path.join(work, tag + "-census.json")
    census = subprocess.Popen(["ip", "netns", "exec", ns, sys.executable,
                               os.path.join(ROOT, "tests", "bench", "rtps_census.py"), "all", census_file])
    _, err = launcher.communicate()
    census.send_signal(signal.SIGTERM)
    census.wait()
    if launcher.returncode != 0:
        sys.exit("covernet run failed (%s):\n%s" % (tag, err[-3000:]))
    summary = json.load(open(os.path.join(out, "summary.json")))
    return json.load(open(census_file)), summary


def sn_address(split):
    # The clock is .1, then the agents in mission order: the SNs first (docs/deploy.md).
    return {"10.77.0.%d" % (2 + i) for i in range(split * split)}


def row(label, split, census, summary):
    steps = summary["steps_executed"]
    sns = sn_address(split)
    k = census["submessages"]
    hb_pairs = [p for p, c in census["pairs"].items() if c.get("HEARTBEAT", 0) > 0]
    sn_sn = [p for p in hb_pairs if all(a in sns for a in p.split(">"))]
    sn_sn_msgs = sum(sum(c.values()) for p, c in census["pairs"].items() if all(a in sns for a in p.split(">")))
    return "| %s | %d | %d | %d | %.1f | %.1f | %.1f | %d | %d | %d |" % (
        label, split * split, summary["processes"] + 1, steps, k.get("DATA", 0) / steps,
        k.get("HEARTBEAT", 0) / steps, k.get("ACKNACK", 0) / steps, len(hb_pairs), len(sn_sn), sn_sn_msgs)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--baseline", default=None)
    p.add_argument("--splits", default="2,4")
    p.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args()
    if not a.inside:
        argv = [os.path.join(ROOT, "tests", "integration", "netns_run.sh"), sys.executable,
                os.path.abspath(__file__), "--inside"] + sys.argv[1:]
        os.execv(argv[0], argv)
    subprocess.run(["ip", "link", "set", "lo", "up"], check=True)
    work = tempfile.mkdtemp(prefix="control-traffic-")
    print("| build | SNs | processes | executed steps | DATA / step | HEARTBEAT / step | ACKNACK / step "
          "| host pairs with heartbeats | of them SN-SN | SN-SN submessages in all |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    builds = [("this", a.build)] + ([("baseline", a.baseline)] if a.baseline else [])
    for split in (int(s) for s in a.splits.split(",")):
        scenario = os.path.join(work, "split%d.yaml" % split)
        scenario_for(split, scenario)
        for label, build in builds:
            print("measuring %d SNs with %s ..." % (split * split, label), file=sys.stderr, flush=True)
            census, summary = census_of_run(os.path.abspath(build), scenario, work, "%s-%d" % (label, split))
            print(row(label, split, census, summary), flush=True)


if __name__ == "__main__":
    main()
