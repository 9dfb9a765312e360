#!/usr/bin/env bash
# The dashboard's cost, measured back to back in one script run inside a
# private network namespace (netns_run.sh; `run` starts DDS processes):
#  1. a paper scenario in lockstep `covernet run`, REPEATS times each way,
#     interleaved: with the dashboard served and with --no-dashboard (the event
#     log is recorded either way); prints each wall time and the ratio of the
#     medians. Every run must write sim's mscr.csv.
#  2. the same scenario with area.split SPLIT (SPLIT^2 SNs; 8 = 64): the run
#     with the page open in headless chromium from start to end: the events
#     the station published (per wall second and per sim second), the event
#     log's size, the ground station's peak resident memory with and without
#     the dashboard, and the page's JavaScript heap at the end.
# Usage: tests/bench/dashboard_cost.sh [BUILD_DIR] [SCENARIO] [REPEATS] [SPLIT]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
scenario=$(realpath "${2:-$root/deploy/scenarios/area-xy-full.yaml}")
repeats=${3:-3}
split=${4:-8}
if [[ "${5:-}" != --inside ]]; then
  exec "$root/tests/integration/netns_run.sh" "$0" "$build" "$scenario" "$repeats" "$split" --inside
fi
bin=$build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { grep -E "^  \"$2\": " "$1/summary.json" | head -1 | sed -E 's/.*: ([^,]*),?$/\1/'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# Peak resident memory (kB) of the ground station while RUN_DIR's mission runs; stops when the launcher PID does.
station_peak_kb() {
  local launcher=$1 peak=0 pid kb
  while kill -0 "$launcher" 2> /dev/null; do
    pid=$(pgrep -f 'covernet-ground-station ' | head -1 || true)
    if [[ -n $pid ]]; then
      kb=$(awk '/^VmHWM:/ { print $2 }' "/proc/$pid/status" 2> /dev/null || echo 0)
      (( ${kb:-0} > peak )) && peak=$kb
    fi
    sleep 0.2
  done
  echo "$peak"
}

name=$(basename "$scenario" .yaml)
"$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null
echo "## $name: lockstep run with and without the dashboard ($repeats each, interleaved)"
echo
printf '| run | dashboard [s] | --no-dashboard [s] |\n|---:|---:|---:|\n'
: > "$work/with"; : > "$work/without"
for i in $(seq 1 "$repeats"); do
  for mode in with without; do
    flags=(--http 127.0.0.1:0)
    [[ $mode == without ]] && flags=(--no-dashboard)
    out=$work/$mode-$i
    t0=$(date +%s.%N)
    "$bin/covernet" run "$scenario" --out "$out" -q "${flags[@]}" > /dev/null 2> "$out.err" ||
      { cat "$out.err" >&2; exit 1; }
    t1=$(date +%s.%N)
    cmp -s "$work/sim/mscr.csv" "$out/mscr.csv" || { echo "run != sim ($mode $i)" >&2; exit 1; }
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f\n", b - a }' >> "$work/$mode"
  done
  printf '| %d | %s | %s |\n' "$i" "$(sed -n "${i}p" "$work/with")" "$(sed -n "${i}p" "$work/without")"
done
w=$(median < "$work/with"); wo=$(median < "$work/without")
awk -v w="$w" -v wo="$wo" 'BEGIN { printf "\nmedian: dashboard %.2f s, --no-dashboard %.2f s, ratio %.3f\n\n", w, wo, w / wo }'

sns=$((split * split))
big=$work/$name-split$split.yaml
sed -E "s/^( *split:) *[0-9]+/\1 $split/" "$scenario" | sed -E "s/^name: .*/name: $name-split$split/" > "$big"
grep -qE "^ *split: $split\b" "$big" || { echo "could not set area.split in $big" >&2; exit 1; }
echo "## $name with area.split $split ($sns SNs): the page open during the whole run"
echo
for mode in without with; do
  out=$work/big-$mode
  # Lingering, the station still serves the end to a page that is slow to load.
  flags=(--http 127.0.0.1:0 --dashboard-linger 10)
  [[ $mode == without ]] && flags=(--no-dashboard)
  t0=$(date +%s.%N)
  "$bin/covernet" run "$big" --out "$out" -q "${flags[@]}" > /dev/null 2> "$out.err" &
  launcher=$!
  station_peak_kb "$launcher" > "$out.peak" &
  watcher=$!
  if [[ $mode == with ]]; then
    PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 HOME="$work/home" NODE_PATH="$root/tests/e2e/node_modules" \
      node "$root/tests/bench/dashboard_page_memory.js" "$out" > "$work/page.json"
  fi
  wait "$launcher" || true
  wait "$watcher"
  t1=$(date +%s.%N)
  [[ -f $out/summary.json ]] || { cat "$out.err" >&2; exit 1; }
  echo "$t0 $t1" > "$out.wall"
done
events=$(wc -l < "$work/big-with/dashboard/events.jsonl")
bytes=$(stat -c %s "$work/big-with/dashboard/events.jsonl")
kinds=$(awk 'match($0, /"kind":"[a-z_]+"/) { print substr($0, RSTART + 8, RLENGTH - 9) }' \
          "$work/big-with/dashboard/events.jsonl" | sort | uniq -c | sort -rn |
        awk '{ printf "%s%s %d", (NR > 1 ? ", " : ""), $2, $1 }')
run_wall=$(field "$work/big-with" wall_s); sim_end=$(field "$work/big-with" sim_end)
awk -v e="$events" -v b="$bytes" -v w="$run_wall" -v s="$sim_end" -v k="$kinds" \
    -v pw="$(cat "$work/big-with.peak")" -v po="$(cat "$work/big-without.peak")" \
    -v ww="$(field "$work/big-without" wall_s)" 'BEGIN {
  printf "| figure | value |\n|---|---:|\n"
  printf "| run wall with the page open [s] | %.1f |\n", w
  printf "| run wall with --no-dashboard [s] | %.1f |\n", ww
  printf "| sim time [s] | %.0f |\n", s
  printf "| events published | %d |\n", e
  printf "| events per wall second | %.0f |\n", e / w
  printf "| events per sim second | %.2f |\n", e / s
  printf "| event log [MB] | %.2f |\n", b / 1e6
  printf "| ground station peak RSS, dashboard [MB] | %.1f |\n", pw / 1024
  printf "| ground station peak RSS, --no-dashboard [MB] | %.1f |\n", po / 1024
  printf "\nevents by kind: %s\n", k }'
node -e '
  const p = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  console.log(`page: ${p.streamed} events streamed after the snapshot, JS heap ${(p.heap_used / 1e6).toFixed(1)} MB ` +
              `used of ${(p.heap_total / 1e6).toFixed(1)} MB, ${p.nodes} DOM nodes, snapshot ${(p.state_bytes / 1e6).toFixed(2)} MB`);
' "$work/page.json"
