#!/usr/bin/env bash
# Usage: fault_run_test.sh faults|realtime-kill|realtime-freeze|outage BIN_DIR SCENARIO [BASELINE]
# Must run inside netns_run.sh (it starts DDS processes).
#   faults: SCENARIO has kill faults on gn0, gateway and ground_station (and may
#           freeze others). `covernet run` (lockstep) must apply each at its sim
#           time, every killed process must resume from its store, every report
#           must arrive exactly once, and mscr.csv must equal `covernet sim`'s
#           byte for byte (sim ignores the faults).
#   realtime-kill: the same SCENARIO in real time (rate 50): every kill and
#           restart applied, each killed process resumes from its store, every
#           report delivered exactly once, the mission ends before its
#           limit, and each hop drops no more duplicates than the loss and
#           the kills explain (duplicate_bound.py). BASELINE, a scenario with a kill for good (no
#           restart_after), is refused in real time (exit 2, saying why).
#   realtime-freeze: SCENARIO freezes processes; a real-time run must still
#           deliver every report exactly once.
#   outage: SCENARIO is BASELINE plus a 200 s GN-gateway outage. In sim the GN
#           buffers through it and delivers everything afterwards, MSCR 1.0
#           comes later than in BASELINE and no report reaches the ground
#           station during the outage; `covernet run` equals sim.
set -euo pipefail
kind=$1; bin=$2; scenario=$3; baseline=${4:-}
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
no_children_left() { wait_for 10 "every child to stop" no_agent_processes; }

if [[ $kind == faults ]]; then
  "$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null 2> "$work/sim.err"
  grep -q "fault(s) ignored" "$work/sim.err" || fail "sim did not say it ignores the faults"
  check_delivery "$work/sim"
  status=0
  timeout 200 "$bin/covernet" run "$scenario" --out "$work/run" -q > /dev/null 2> "$work/run.err" || status=$?
  cat "$work/run.err"
  [[ $status -eq 0 ]] || fail "launcher exited $status"
  check_delivery "$work/run"
  for target in gn0 gateway ground_station; do
    grep -Eq "fault [0-9]+: kill $target\$" "$work/run.err" || fail "$target was not killed"
    grep -Eq "fault [0-9]+: restart $target\$" "$work/run.err" || fail "$target was not restarted"
    grep -q "resuming after step" "$work/run/logs/$target.log" || fail "$target did not resume from its store"
  done
  # Restarted hops resume their retransmission timers and counters: the
  # totals equal sim's, as if nobody had died.
  for f in delivered duplicates_dropped retransmissions lost_transmissions; do
    [[ "$(field "$work/run" $f)" == "$(field "$work/sim" $f)" ]] || fail "$f: run $(field "$work/run" $f), sim $(field "$work/sim" $f)"
  done
  [[ "$(field "$work/run" rejected)" == "0" ]] || fail "reports rejected"
  cmp "$work/sim/mscr.csv" "$work/run/mscr.csv" || fail "run with faults and sim timelines differ"
  echo "  mscr.csv identical ($(wc -l < "$work/run/mscr.csv") lines)"
  no_children_left
  check_shm_left "$kind" 1
elif [[ $kind == realtime-kill ]]; then
  status=0
  timeout 150 "$bin/covernet" run "$scenario" --out "$work/rt" --mode realtime --rate 50 -q > /dev/null 2> "$work/rt.err" || status=$?
  cat "$work/rt.err"
  [[ $status -eq 0 ]] || fail "launcher exited $status"
  for target in gn0 gateway ground_station; do
    grep -Eq "fault [0-9]+: kill $target\$" "$work/rt.err" || fail "$target was not killed"
    grep -Eq "fault [0-9]+: restart $target\$" "$work/rt.err" || fail "$target was not restarted"
    grep -q "resuming after step" "$work/rt/logs/$target.log" || fail "$target did not resume from its store"
  done
  check_delivery "$work/rt"
  [[ "$(field "$work/rt" rejected)" == "0" ]] || fail "reports rejected"
  [[ "$(field "$work/rt" reached_time_limit)" == false ]] || fail "ran into time.limit"
  # Duplicates per hop within what the 10 % SN-GN loss and the kills of each
  # hop and of its sender predict (the model and its reasoning: duplicate_bound.py).
  python3 "$(dirname "${BASH_SOURCE[0]}")/duplicate_bound.py" "$work/rt" gn0:sn0,sn1,sn2,sn3:0.1:1 \
    gateway:gn0:0:2 ground_station:gateway:0:2 || fail "more duplicates than loss and kills explain"
  no_children_left
  status=0
  "$bin/covernet" run "$baseline" --out "$work/rt-for-good" --mode realtime -q > /dev/null 2> "$work/fg.err" || status=$?
  [[ $status -eq 2 ]] || fail "real time with a kill for good exited $status, expected 2"
  grep -q "without restart_after needs --mode lockstep" "$work/fg.err" || fail "real time did not say why it refuses a kill for good"
elif [[ $kind == realtime-freeze ]]; then
  status=0
  timeout 120 "$bin/covernet" run "$scenario" --out "$work/rt" --mode realtime --rate 50 -q > /dev/null 2> "$work/rt.err" || status=$?
  cat "$work/rt.err"
  [[ $status -eq 0 ]] || fail "launcher exited $status"
  grep -Eq "fault [0-9]+: freeze gn0" "$work/rt.err" || fail "gn0 was not frozen"
  grep -Eq "fault [0-9]+: thaw gn0" "$work/rt.err" || fail "gn0 was not thawed"
  check_delivery "$work/rt"
  for log in "$work"/rt/logs/*.log; do
    grep -q "stopped after" "$log" || fail "$log: process did not stop cleanly"
  done
  no_children_left
elif [[ $kind == outage ]]; then
  "$bin/covernet" sim "$baseline" --out "$work/base" -q > /dev/null
  "$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null
  check_delivery "$work/base"
  check_delivery "$work/sim"
  read -r start end < <(sed -nE 's/.*outages: \[\{start: ([0-9.]+), end: ([0-9.]+)\}\].*/\1 \2/p' "$scenario")
  [[ -n "$start" ]] || fail "no outage in $scenario"
  t_base=$(field "$work/base" "t_mscr_1.0"); t_out=$(field "$work/sim" "t_mscr_1.0")
  awk -v a="$t_out" -v b="$t_base" 'BEGIN { exit !(a > b) }' || fail "MSCR 1.0 at $t_out with the outage, $t_base without"
  # Nothing crosses the link during the outage: no new report after the
  # pipeline drains (two hops, a few steps) until the link is back.
  late=$(awk -F, -v s="$start" -v e="$end" 'NR > 1 && $1 > s + 5 && $1 < e' "$work/sim/mscr.csv" | wc -l)
  [[ $late -eq 0 ]] || fail "$late MSCR rows during the outage [$start, $end)"
  after=$(awk -F, -v e="$end" 'NR > 1 && $1 >= e' "$work/sim/mscr.csv" | wc -l)
  [[ $after -gt 0 ]] || fail "nothing delivered after the outage"
  peak_base=$(sed -n '/"gn0": {/,/}/p' "$work/base/summary.json" | sed -nE 's/.*"peak_held": ([0-9]+).*/\1/p')
  peak_out=$(sed -n '/"gn0": {/,/}/p' "$work/sim/summary.json" | sed -nE 's/.*"peak_held": ([0-9]+).*/\1/p')
  [[ $peak_out -gt $peak_base ]] || fail "GN peak held $peak_out with the outage, $peak_base without"
  echo "  MSCR 1.0 at $t_out s with the outage, $t_base s without; GN held up to $peak_out bundles (vs $peak_base)"
  "$bin/covernet" run "$scenario" --out "$work/run" -q > /dev/null
  check_delivery "$work/run"
  cmp "$work/sim/mscr.csv" "$work/run/mscr.csv" || fail "run and sim timelines differ"
  echo "  mscr.csv identical ($(wc -l < "$work/run/mscr.csv") lines)"
  check_shm_left "$kind" 0
  no_children_left
else
  echo "unknown kind $kind" >&2; exit 2
fi
echo "PASS"
