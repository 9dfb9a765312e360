#!/usr/bin/env bash
# Wall time of the nine paper area scenarios under `covernet sim` (one process)
# and lockstep `covernet run` (one process per agent over DDS), and their ratio,
# measured back to back in this one script run. `run` starts DDS processes, so
# everything runs in a private network namespace (netns_run.sh).
# Usage: tests/bench/area_wall.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
if [[ "${2:-}" != --inside ]]; then
  exec "$root/tests/integration/netns_run.sh" "$0" "$build" --inside
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { grep -E "^  \"$2\": " "$1/summary.json" | head -1 | sed -E 's/.*: ([^,]*),?$/\1/'; }

printf '| scenario | steps executed | sim wall [s] | run wall [s] | run / sim | run steps/s | sim time / run wall |\n'
printf '|---|---:|---:|---:|---:|---:|---:|\n'
for mode in full mobile fixed; do
  for policy in xy eddy bfs; do
    name=area-$policy-$mode
    scenario=$root/deploy/scenarios/$name.yaml
    t0=$(date +%s.%N)
    "$build/bin/covernet" sim "$scenario" --out "$work/sim-$name" -q > /dev/null
    t1=$(date +%s.%N)
    "$build/bin/covernet" run "$scenario" --out "$work/run-$name" -q > /dev/null
    t2=$(date +%s.%N)
    cmp -s "$work/sim-$name/mscr.csv" "$work/run-$name/mscr.csv" || { echo "run != sim for $name" >&2; exit 1; }
    steps=$(field "$work/run-$name" steps_executed)
    sim_end=$(field "$work/run-$name" sim_end)
    awk -v n="$name" -v s="$steps" -v a="$t0" -v b="$t1" -v c="$t2" -v e="$sim_end" 'BEGIN {
      sim = b - a; run = c - b;
      printf "| %s | %d | %.2f | %.2f | %.0f | %.0f | %.0fx |\n", n, s, sim, run, run / sim, s / run, e / run }'
  done
done
