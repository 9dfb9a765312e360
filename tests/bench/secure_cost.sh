#!/usr/bin/env bash
# Wall time of one paper scenario's lockstep `covernet run`, plain against
# `--secure` (DDS Security: PKI-DH, Access-Permissions, AES-GCM-GMAC) with the
# governance of each protection profile of `covernet security init
# --protection` (encrypt, payload), in ROUNDS rounds in this one script
# run (each round: plain, then each profile), and the ratio of each profile's
# median to plain's. Each run must equal `covernet sim`. DDS processes, so
# inside a private network namespace.
# Usage: tests/bench/secure_cost.sh [BUILD_DIR] [SCENARIO] [ROUNDS] [PROFILES]
#   PROFILES: comma-separated, default encrypt
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
scenario=$(realpath "${2:-$root/deploy/scenarios/area-bfs-mobile.yaml}")
rounds=${3:-5}
profiles=${4:-encrypt}
if [[ "${5:-}" != --inside ]]; then
  exec "$root/tests/integration/netns_run.sh" "$0" "$build" "$scenario" "$rounds" "$profiles" --inside
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
IFS=, read -r -a kinds <<< "$profiles"
"$build/bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null
for k in "${kinds[@]}"; do
  "$build/bin/covernet" security init "$work/keys-$k" --scenario "$scenario" --protection "$k" > /dev/null
done

# timed MODE I ARGS...: one run's wall time in seconds, checked against sim.
timed() {
  local mode=$1 i=$2 t0 t1
  shift 2
  t0=$(date +%s.%N)
  "$build/bin/covernet" run "$scenario" --out "$work/$mode-$i" -q "$@" > /dev/null 2> "$work/$mode-$i.err" ||
    { cat "$work/$mode-$i.err" >&2; exit 1; }
  t1=$(date +%s.%N)
  cmp -s "$work/sim/mscr.csv" "$work/$mode-$i/mscr.csv" || { echo "$mode run $i != sim" >&2; exit 1; }
  rm -rf "$work/$mode-$i"
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'
}

echo "scenario $(basename "$scenario" .yaml), $rounds rounds of plain, ${profiles//,/, } (secure)"
: > "$work/plain.times"
for k in "${kinds[@]}"; do : > "$work/$k.times"; done
for i in $(seq "$rounds"); do
  line="round $i: plain $(timed plain "$i" | tee -a "$work/plain.times") s"
  echo >> "$work/plain.times"
  for k in "${kinds[@]}"; do
    line+=", $k $(timed "$k" "$i" --secure "$work/keys-$k" | tee -a "$work/$k.times") s"
    echo >> "$work/$k.times"
  done
  echo "$line"
done
median() { sort -g "$1" | awk 'NF { v[++n] = $1 } END { print (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }'; }
p=$(median "$work/plain.times")
printf 'median wall: plain %.2f s\n' "$p"
for k in "${kinds[@]}"; do
  awk -v p="$p" -v s="$(median "$work/$k.times")" -v k="$k" \
    'BEGIN { printf "median wall: %s %.2f s, %s / plain %.2f\n", k, s, k, s / p }'
done
