#!/usr/bin/env python3
"""Writes a field-scale monitoring-point map for `covernet plan-ropes`: n
points on a 4 m grid (ceil(sqrt n) per row), each jittered by up to 0.5 m in
x and y, or with --uniform n points uniformly at random over the same
square, on the paper maps' slope (z = 10.5 y / 32), millimetres, fixed seed.

Usage: ropeway_field_map.py [--uniform] N OUT.csv
"""
import math
import random
import sys


def main() -> int:
    args = sys.argv[1:]
    uniform = bool(args) and args[0] == "--uniform"
    if uniform:
        args = args[1:]
    if len(args) != 2 or not args[0].isdigit() or int(args[0]) < 1:
        print("usage: ropeway_field_map.py [--uniform] N OUT.csv  (N >= 1 points)", file=sys.stderr)
        return 2
    n = int(args[0])
    side = math.ceil(math.sqrt(n))
    rng = random.Random(7)
    with open(args[1], "w", encoding="ascii") as out:
        out.write("x,y,z\n")
        for i in range(n):
            if uniform:
                x, y = rng.uniform(0.0, 4.0 * side), rng.uniform(0.0, 4.0 * side)
            else:
                x = 4.0 * (i % side) + rng.uniform(-0.5, 0.5)
                y = 4.0 * (i // side) + rng.uniform(-0.5, 0.5)
            out.write(f"{x:.3f},{y:.3f},{10.5 * y / 32.0:.3f}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
