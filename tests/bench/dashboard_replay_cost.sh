#!/usr/bin/env bash
# The dashboard with a swarm too large to run on this host: `covernet sim
# --event-log` records what the ground station's page would show, `covernet
# replay` serves it, and headless chromium opens it (dashboard_page_memory.js).
# Prints the sim's wall time, the event log (events, per sim second, size, by
# kind) and the page (time until it shows the mission over, JS heap, DOM
# nodes, state size). Replay serves HTTP on 127.0.0.1 only; no DDS is started.
# Usage: tests/bench/dashboard_replay_cost.sh [BUILD_DIR] [SCENARIO]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
scenario=$(realpath "${2:-$root/tests/integration/scenarios/swarm-256sn-4gn.yaml}")
bin=$build/bin
work=$(mktemp -d)
replay=
trap '[[ -n $replay ]] && kill "$replay" 2> /dev/null; rm -rf "$work"' EXIT

t0=$(date +%s.%N)
"$bin/covernet" sim "$scenario" --out "$work/sim" --event-log -q > "$work/sim.out"
t1=$(date +%s.%N)
log=$work/sim/dashboard/events.jsonl
sim_end=$(grep -E '^  "sim_end": ' "$work/sim/summary.json" | sed -E 's/.*: ([^,]*),?$/\1/')
read -r agents kinds < <(python3 -c '
import collections, json, sys
kinds, agents = collections.Counter(), set()
for line in open(sys.argv[1]):
    e = json.loads(line)
    kinds[e["kind"]] += 1
    if e["kind"] == "counters":
        agents.add(e["agent"])
print(len(agents), ", ".join(f"{k} {n}" for k, n in kinds.most_common()))
' "$log")
echo "## $(basename "$scenario" .yaml): sim --event-log, then replay with the page open"
echo
awk -v w0="$t0" -v w1="$t1" -v e="$(wc -l < "$log")" -v b="$(stat -c %s "$log")" -v s="$sim_end" -v n="$agents" 'BEGIN {
  printf "| figure | value |\n|---|---:|\n"
  printf "| agents with counters in the log | %d |\n", n
  printf "| sim wall with --event-log [s] | %.2f |\n", w1 - w0
  printf "| sim time [s] | %.0f |\n", s
  printf "| events | %d |\n", e
  printf "| events per sim second | %.2f |\n", e / s
  printf "| event log [MB] | %.2f |\n", b / 1e6 }'

mkdir -p "$work/page/dashboard"
"$bin/covernet" replay "$work/sim" --http 127.0.0.1:0 --for 600 > "$work/replay.out" 2> "$work/replay.err" &
replay=$!
for _ in $(seq 600); do
  url=$(sed -nE 's/^covernet replay: dashboard at (http:[^ ]+)$/\1/p' "$work/replay.out")
  [[ -n $url ]] && break
  kill -0 "$replay" 2> /dev/null || { cat "$work/replay.err" >&2; exit 1; }
  sleep 0.1
done
[[ -n $url ]] || { echo "replay never served" >&2; exit 1; }
echo "$url" > "$work/page/dashboard/address"
echo '{}' > "$work/page/summary.json"
PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 HOME="$work/home" NODE_PATH="$root/tests/e2e/node_modules" \
  node "$root/tests/bench/dashboard_page_memory.js" "$work/page" > "$work/page.json"
node -e '
  const p = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
  console.log(`| page: opened to "mission over" [ms] | ${p.ready_ms} |`);
  console.log(`| page: JS heap used [MB] | ${(p.heap_used / 1e6).toFixed(1)} |`);
  console.log(`| page: DOM nodes | ${p.nodes} |`);
  console.log(`| page: state [MB] | ${(p.state_bytes / 1e6).toFixed(2)} |`);
' "$work/page.json"
echo
echo "events by kind: $kinds"
