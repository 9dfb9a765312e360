#!/usr/bin/env bash
# `make demo`: the default job. The paper's area-sensing mission (BFS SNs, a
# patrolling GN) as one process per agent over DDS, then its summary and plot.
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
out=${COVERNET_DEMO_OUT:-$root/runs/demo-area-bfs-mobile}

echo "== covernet coverage: the seed-000 worked example (paper Fig. 1 / Table 1)"
"$build/bin/covernet" coverage "$root/deploy/scenarios/seed000-fig1.yaml"
echo
echo "== covernet run: area-bfs-mobile, 7 processes on the DDS bus (localhost only)"
"$build/bin/covernet" run "$root/deploy/scenarios/area-bfs-mobile.yaml" --out "$out"
echo
echo "summary: $out/summary.json"
echo "plot:    $out/mscr.svg"
