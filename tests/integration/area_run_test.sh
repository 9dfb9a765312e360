#!/usr/bin/env bash
# Usage: area_run_test.sh equals-sim|swarm|gn-count|realtime|child-dies|restart|damaged-store|transport-model BIN_DIR SCENARIO...
# Must run inside netns_run.sh (it starts DDS processes).
#   equals-sim: `covernet run` (lockstep, one process per agent) must write the
#               same mscr.csv, byte for byte, as `covernet sim`, and deliver
#               every generated report exactly once, ending at the same
#               step (sim_end, steps_executed, reached_time_limit).
#   swarm:      equals-sim for a mission of many agents, which (by default)
#               discovers through a Discovery Server the launcher starts, and
#               logs no liveliness loss (nothing is killed).
#   gn-count:   SCENARIO has gn.count > 1: as equals-sim, and one covernet-gn
#               process ran per GN, each carried bundles, and every agent's
#               counters in summary.json equal sim's.
#   realtime:   a real-time run must still deliver every report exactly once.
#   child-dies: SIGKILL of the GN mid-mission must stop the launcher with a
#               non-zero exit naming the process and its log, and stop every child.
#   transport-model: SCENARIO has links' packet_loss or bandwidth; without
#               --netns the agents model them as delivery delays: lockstep
#               `run` still equals `sim`, and summary.json counts the delayed
#               envelopes (none in sim).
#   damaged-store: with --restart, a hop's store is emptied (its -wal deleted)
#               and the hop SIGKILLed mid-mission, once for the ground station's
#               report log and once for the gateway's bundle store: the restarted
#               hop must refuse the store (exit 3) and the launcher must stop
#               without restarting it again, exit 1, with a summary.json naming
#               the hop and what it lost; never finish with fewer reports (it
#               used to end "delivered 494 / 1364", exit 0) nor hang.
#   restart:    with --restart, SIGKILL of the GN, an SN and the ground station
#               mid-mission: each resumes from its store, nothing is lost or
#               counted twice, and the mission completes.
set -euo pipefail
kind=$1; bin=$2; shift 2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

for scenario in "$@"; do
  name=$(basename "$scenario" .yaml)
  echo "== $name ($kind)"
  if [[ $kind == child-dies ]]; then
    "$bin/covernet" run "$scenario" --out "$work/$name-die" -q > /dev/null 2> "$work/err" &
    launcher=$!
    # Mid-mission is when the ground station has written MSCR rows (the header
    # and one step), not a wall-clock second after the GN appeared.
    wait_for 120 "the mission's first MSCR row" at_least_rows "$work/$name-die" 2
    pkill -KILL -f "covernet-gn .*--id gn0" || fail "no GN process to kill"
    status=0; wait $launcher || status=$?
    cat "$work/err"
    [[ $status -ne 0 ]] || fail "launcher exited 0 after a child died"
    grep -q "gn0 was killed by signal" "$work/err" || fail "launcher did not name the dead process"
    grep -q "log: .*logs/gn0.log" "$work/err" || fail "launcher did not name the log"
    wait_for 10 "every child to stop" no_agent_processes
    continue
  fi
  if [[ $kind == damaged-store ]]; then
    for hop in ground_station gateway; do
      dir=$work/$name-damaged-$hop
      store=$dir/stores/$hop.db exe=covernet-gateway
      [[ $hop == ground_station ]] && store=$dir/stores/ground_station-reports.db exe=covernet-ground-station
      timeout 200 "$bin/covernet" run "$scenario" --out "$dir" --restart 3 -q > /dev/null 2> "$work/err" &
      launcher=$!
      wait_while_running $launcher 120 "30 MSCR rows" at_least_rows "$dir" 30
      # Frozen first, so that it writes nothing into the emptied file.
      pkill -STOP -f "bin/$exe " || fail "no $exe to freeze"
      : > "$store"
      rm -f "$store-wal"
      pkill -KILL -f "bin/$exe " || fail "no $exe to kill"
      status=0; wait $launcher || status=$?
      cat "$work/err"
      [[ $status -eq 1 ]] || fail "$hop: launcher exited $status after the store was emptied, expected 1"
      grep -q "$hop found its store damaged" "$work/err" || fail "$hop: launcher did not say which store was damaged"
      grep -q '"complete": false' "$dir/summary.json" || fail "$hop: summary.json does not say the run is incomplete"
      grep -q "\"hop\": \"$hop\"" "$dir/summary.json" || fail "$hop: summary.json does not name the hop"
      grep -q "wiped or replaced" "$dir/summary.json" || fail "$hop: summary.json does not say what was lost"
      [[ $(grep -c "restarting it" "$work/err") -eq 1 ]] || fail "$hop: a damaged store must not be restarted into"
      wait_for 10 "every child to stop" no_agent_processes
    done
    continue
  fi
  if [[ $kind == restart ]]; then
    # Kills follow the mission's progress (rows in the ground station's
    # mscr.csv, restarts in the logs), not wall time, so a loaded machine
    # changes when they happen but not what they hit. The SN dies while the
    # GN's new process is joining: what the SN reported sending just before
    # its death must still reach the new GN.
    dir=$work/$name-restart
    timeout 200 "$bin/covernet" run "$scenario" --out "$dir" --restart 3 -q > /dev/null 2> "$work/err" &
    launcher=$!
    # Up to 120 s: a restart that is never discovered is retried after 30 s.
    await() { wait_while_running $launcher 120 "$@"; }
    await "30 MSCR rows" at_least_rows "$dir" 30
    pkill -KILL -f "bin/covernet-gn .*--id gn0" || fail "no GN to kill"
    await "the GN's restart" count_in "holds .* bundles" "$dir/logs/gn0.log" 2
    pkill -KILL -f "bin/covernet-sn .*--id sn1" || fail "no SN to kill"
    await "the SN's resumption" count_in "resuming after step" "$dir/logs/sn1.log" 1
    target=$(( $(mscr_rows "$dir") + 30 ))
    await "$target MSCR rows" at_least_rows "$dir" $target
    pkill -KILL -f "bin/covernet-ground-station" || fail "no ground station to kill"
    status=0; wait $launcher || status=$?
    cat "$work/err"
    [[ $status -eq 0 ]] || fail "launcher exited $status"
    [[ $(grep -c "restarting it" "$work/err") -eq 3 ]] || fail "expected three restarts"
    check_delivery "$dir"
    for p in gn0 sn1 ground_station; do
      grep -q "resuming after step" "$dir/logs/$p.log" || fail "$p did not resume"
    done
    continue
  fi
  if [[ $kind == transport-model ]]; then
    "$bin/covernet" sim "$scenario" --out "$work/$name-sim" -q > /dev/null
    "$bin/covernet" run "$scenario" --out "$work/$name-run" -q > /dev/null 2> "$work/err"
    grep -q "packet_loss and bandwidth are modelled" "$work/err" || fail "$name: no note that the transport is modelled"
    check_delivery "$work/$name-run"
    cmp "$work/$name-sim/mscr.csv" "$work/$name-run/mscr.csv" || fail "$name: run and sim timelines differ"
    delayed=$(field "$work/$name-run" envelopes_delayed)
    [[ "$delayed" -gt 0 ]] || fail "$name: no envelope was delayed"
    [[ "$(field "$work/$name-sim" envelopes_delayed)" == 0 ]] || fail "$name: sim delayed envelopes"
    echo "  mscr.csv identical to sim; $delayed envelopes delayed, wall $(field "$work/$name-run" wall_s) s"
  elif [[ $kind == gn-count ]]; then
    "$bin/covernet" sim "$scenario" --out "$work/$name-sim" -q > /dev/null
    "$bin/covernet" run "$scenario" --out "$work/$name-run" -q
    check_delivery "$work/$name-run"
    cmp "$work/$name-sim/mscr.csv" "$work/$name-run/mscr.csv" || fail "$name: run and sim timelines differ"
    gns=$(python3 "$(dirname "${BASH_SOURCE[0]}")/swarm_summary_check.py" "$work/$name-sim" "$work/$name-run") \
      || fail "$name: run and sim summaries differ"
    echo "  mscr.csv and every agent's counters identical; $gns GN processes"
  elif [[ $kind == equals-sim || $kind == swarm ]]; then
    "$bin/covernet" sim "$scenario" --out "$work/$name-sim" -q > /dev/null
    "$bin/covernet" run "$scenario" --out "$work/$name-run" > "$work/out" 2> "$work/err" \
      || { cat "$work/out" "$work/err"; fail "run failed"; }
    cat "$work/out"
    check_delivery "$work/$name-run"
    cmp "$work/$name-sim/mscr.csv" "$work/$name-run/mscr.csv" || fail "$name: run and sim timelines differ"
    echo "  mscr.csv identical ($(wc -l < "$work/$name-run/mscr.csv") lines)"
    # The mission ends at the same step, for the same reason.
    for key in sim_end steps_executed reached_time_limit; do
      [[ "$(field "$work/$name-sim" $key)" == "$(field "$work/$name-run" $key)" ]] ||
        fail "$name: $key $(field "$work/$name-run" $key) in run, $(field "$work/$name-sim" $key) in sim"
    done
    grep "agents ready" "$work/err" || fail "$name: no start-up line"
    if [[ $kind == swarm ]]; then
      [[ -s "$work/$name-run/fastdds/client.xml" ]] || fail "$name: no Discovery Server client profile"
      grep -q "CLIENT" "$work/$name-run/fastdds/client.xml" || fail "$name: the profile is not a client's"
      # Nothing is killed here: a liveliness loss (the clock logs it on stdout)
      # would be false, e.g. one counted while processes were still starting.
      if grep -h "liveliness .* lost" "$work/out" "$work/err"; then fail "$name: a false DDS liveliness loss"; fi
    fi
  else
    # Rate 500 (a 0.5 s step is 1 ms of wall time): at 2000 a CI machine
    # running another test beside this one fell a second behind and reached
    # time.limit (10 s of wall time there) before the last report arrived.
    "$bin/covernet" run "$scenario" --out "$work/$name-rt" --mode realtime --rate 500 -q
    check_delivery "$work/$name-rt"
    [[ "$(field "$work/$name-rt" mode)" == '"realtime"' ]] || fail "mode not recorded"
  fi
  # Every process must have stopped cleanly and removed its shared memory.
  for log in "$work"/"$name"-*/logs/*.log; do
    [[ $(basename "$log") == discovery-server.log ]] && continue  # not one of ours
    grep -q "stopped after" "$log" || fail "$log: process did not stop cleanly"
  done
done
killed=0
[[ $kind == restart || $kind == child-dies || $kind == damaged-store ]] && killed=1
check_shm_left "$kind" $killed
echo "PASS"
