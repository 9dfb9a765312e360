#!/usr/bin/env python3
"""Usage: swarm_summary_check.py SIM_DIR RUN_DIR

Checks a multi-GN area mission's `covernet run` folder against its `covernet
sim` folder: the same agents with the same counters, more than one GN, a log
of its own for every GN process and bundles carried by each. Prints the number
of GNs; exits 1 naming what differs.
"""
import json
import os
import sys


def agents(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)["agents"]


def main(sim_dir, run_dir):
    sim, run = agents(sim_dir), agents(run_dir)
    problems = []
    if sorted(sim) != sorted(run):
        problems.append(f"agents differ: sim {sorted(sim)}, run {sorted(run)}")
    for agent in sorted(set(sim) & set(run)):
        if sim[agent] != run[agent]:
            problems.append(f"{agent}: sim {sim[agent]}, run {run[agent]}")
    gns = sorted(a for a in run if a.startswith("gn"))
    if len(gns) < 2:
        problems.append(f"expected several GNs, got {gns}")
    for gn in gns:
        if not os.path.isfile(os.path.join(run_dir, "logs", gn + ".log")):
            problems.append(f"{gn}: no process log")
        if run[gn]["transmissions"] == 0:
            problems.append(f"{gn}: carried nothing")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        return 1
    print(len(gns))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
