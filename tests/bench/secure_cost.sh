#!/usr/bin/env bash
# Wall time of one paper scenario's lockstep `covernet run`, plain against
# `--secure` (DDS Security: PKI-DH, Access-Permissions, AES-GCM-GMAC with the
# governance `covernet security init` writes), in PAIRS alternating pairs in
# this one script run, and the ratio of the medians. Each run must equal
# `covernet sim`. DDS processes, so inside a private network namespace.
# Usage: tests/bench/secure_cost.sh [BUILD_DIR] [SCENARIO] [PAIRS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
scenario=$(realpath "${2:-$root/deploy/scenarios/area-bfs-mobile.yaml}")
pairs=${3:-5}
if [[ "${4:-}" != --inside ]]; then
  exec "$root/tests/integration/netns_run.sh" "$0" "$build" "$scenario" "$pairs" --inside
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null
"$build/bin/covernet" security init "$work/keys" --scenario "$scenario" > /dev/null

# timed MODE I ARGS...: one run's wall time in seconds, checked against sim.
timed() {
  local mode=$1 i=$2 t0 t1
  shift 2
  t0=$(date +%s.%N)
  "$build/bin/covernet" run "$scenario" --out "$work/$mode-$i" -q "$@" > /dev/null 2> "$work/$mode-$i.err"
  t1=$(date +%s.%N)
  cmp -s "$work/sim/mscr.csv" "$work/$mode-$i/mscr.csv" || { echo "$mode run $i != sim" >&2; exit 1; }
  rm -rf "$work/$mode-$i"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'
}

echo "scenario $(basename "$scenario" .yaml), $pairs pairs (plain, secure) alternating"
plain=() secure=()
for i in $(seq "$pairs"); do
  plain+=("$(timed plain "$i")")
  secure+=("$(timed secure "$i" --secure "$work/keys")")
  echo "pair $i: plain ${plain[-1]} s, secure ${secure[-1]} s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
p=$(median "${plain[@]}"); s=$(median "${secure[@]}")
awk -v p="$p" -v s="$s" 'BEGIN { printf "median wall: plain %.2f s, secure %.2f s, secure / plain %.2f\n", p, s, s / p }'
