#!/usr/bin/env bash
# Usage: realtime_run_test.sh ends|restart BIN_DIR SCENARIO RATE
# Must run inside netns_run.sh (it starts DDS processes). Real time
# (`covernet run --mode realtime --rate RATE`) on a loss-free SCENARIO:
#   ends:    the mission ends by the lockstep rule, not at time.limit: well
#            before the limit (under a quarter of it), every report delivered
#            once, MSCR 1; summary.json has the schedule lag; the hops' ack
#            timeouts follow the measured round trips, so retransmissions stay
#            under 5 % of the deliveries (0 in a quiet run; the margin is for
#            a loaded machine, where a step can lag a round trip: 2 of 84 seen
#            once over --netns veths), under 15 % when the run fell behind its
#            schedule. Before RTT timing it was 1,219 of 1,364.
#   restart: with --restart 2, SIGKILL of the GN and then of the ground
#            station mid-mission (after rows in mscr.csv, not after wall
#            times): each resumes from its store and the mission completes
#            with every report delivered exactly once, and no more
#            duplicates per hop than the kills explain (duplicate_bound.py).
set -euo pipefail
kind=$1; bin=$2; scenario=$3; rate=$4
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
limit=$(sed -nE 's/^time: \{step: [0-9.]+, limit: ([0-9.]+)\}.*/\1/p' "$scenario")
[[ -n "$limit" ]] || fail "no time.limit in $scenario"

if [[ $kind == ends ]]; then
  dir=$work/rt
  t0=$(date +%s.%N)
  timeout 120 "$bin/covernet" run "$scenario" --out "$dir" --mode realtime --rate "$rate" > "$work/out" 2> "$work/err" \
    || { cat "$work/err"; fail "launcher failed"; }
  t1=$(date +%s.%N)
  cat "$work/out"
  check_delivery "$dir"
  [[ "$(field "$dir" reached_time_limit)" == false ]] || fail "ran into time.limit"
  sim_end=$(field "$dir" sim_end)
  awk -v e="$sim_end" -v l="$limit" 'BEGIN { exit !(e < l / 4) }' || fail "ended at $sim_end s of a $limit s limit"
  grep -q '"schedule_lag": {' "$dir/summary.json" || fail "no schedule_lag in summary.json"
  grep -q '^pace     step lag p50 ' "$work/out" || fail "the summary does not show the pace"
  retx=$(field "$dir" retransmissions); delivered=$(field "$dir" delivered)
  # A run that fell behind (p99 lag over a step, as the pace line says) had
  # peers whose steps, and so contact windows, drifted apart: an ack can miss
  # its window. 6 of 84 seen at load ~12 with a p99 lag of 13 steps.
  bound=5
  grep -q '^pace .*fell behind' "$work/out" && bound=15
  [[ $((retx * 100)) -lt $((delivered * bound)) ]] ||
    fail "$retx retransmissions for $delivered deliveries (bound: under $bound %)"
  [[ "$(field "$dir" duplicates_dropped)" -le "$retx" ]] || fail "more duplicates than retransmissions"
  awk -v e="$sim_end" -v a="$t0" -v b="$t1" -v r="$retx" -v d="$delivered" 'BEGIN {
    printf "  ended at %.1f s sim (limit '"$limit"' s) after %.1f s wall; %d retransmissions for %d deliveries\n", e, b - a, r, d }'
elif [[ $kind == restart ]]; then
  dir=$work/rt-restart
  timeout 150 "$bin/covernet" run "$scenario" --out "$dir" --mode realtime --rate "$rate" --restart 2 -q \
    > /dev/null 2> "$work/err" &
  launcher=$!
  await() { wait_while_running $launcher 60 "$@"; }
  await "10 MSCR rows" at_least_rows "$dir" 10
  pkill -KILL -f "bin/covernet-gn .*--id gn0" || fail "no GN to kill"
  await "the GN's resumption" count_in "resuming after step" "$dir/logs/gn0.log" 1
  target=$(( $(mscr_rows "$dir") + 10 ))
  await "$target MSCR rows" at_least_rows "$dir" $target
  pkill -KILL -f "bin/covernet-ground-station" || fail "no ground station to kill"
  status=0; wait $launcher || status=$?
  cat "$work/err"
  [[ $status -eq 0 ]] || fail "launcher exited $status"
  [[ $(grep -c "restarting it" "$work/err") -eq 2 ]] || fail "expected two restarts"
  check_delivery "$dir"
  [[ "$(field "$dir" rejected)" == 0 ]] || fail "reports rejected"
  [[ "$(field "$dir" reached_time_limit)" == false ]] || fail "ran into time.limit"
  for p in gn0 ground_station; do
    grep -q "resuming after step" "$dir/logs/$p.log" || fail "$p did not resume"
  done
  # Loss-free: duplicates only from the two kills, of a receiver or of its
  # sender (duplicate_bound.py).
  python3 "$(dirname "${BASH_SOURCE[0]}")/duplicate_bound.py" "$dir" gn0:sn0,sn1,sn2,sn3:0:1 \
    gateway:gn0:0:1 ground_station:gateway:0:1 || fail "more duplicates than the kills explain"
else
  echo "unknown kind $kind" >&2; exit 2
fi
echo "PASS"
