#!/usr/bin/env bash
# Usage: area_run_test.sh equals-sim|realtime|child-dies|restart BIN_DIR SCENARIO...
# Must run inside netns_run.sh (it starts DDS processes).
#   equals-sim: `covernet run` (lockstep, one process per agent) must write the
#               same mscr.csv, byte for byte, as `covernet sim`, and deliver
#               every generated report exactly once.
#   realtime:   a real-time run must still deliver every report exactly once.
#   child-dies: SIGKILL of the GN mid-mission must stop the launcher with a
#               non-zero exit naming the process and its log, and stop every child.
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
    for _ in $(seq 100); do pgrep -f "covernet-gn .*--id gn0" > /dev/null && break; sleep 0.05; done
    sleep 1
    pkill -KILL -f "covernet-gn .*--id gn0" || fail "no GN process to kill"
    status=0; wait $launcher || status=$?
    cat "$work/err"
    [[ $status -ne 0 ]] || fail "launcher exited 0 after a child died"
    grep -q "gn0 was killed by signal" "$work/err" || fail "launcher did not name the dead process"
    grep -q "log: .*logs/gn0.log" "$work/err" || fail "launcher did not name the log"
    sleep 0.2
    ! pgrep -f "covernet-(sn|gn|gateway|ground-station) " > /dev/null || fail "children left running"
    continue
  fi
  if [[ $kind == restart ]]; then
    timeout 150 "$bin/covernet" run "$scenario" --out "$work/$name-restart" --restart 3 -q > /dev/null 2> "$work/err" &
    launcher=$!
    for _ in $(seq 100); do pgrep -f "bin/covernet-gn .*--id gn0" > /dev/null && break; sleep 0.05; done
    sleep 1.5; pkill -KILL -f "bin/covernet-gn .*--id gn0" || fail "no GN to kill"
    sleep 1; pkill -KILL -f "bin/covernet-sn .*--id sn1" || fail "no SN to kill"
    sleep 0.7; pkill -KILL -f "bin/covernet-ground-station" || fail "no ground station to kill"
    status=0; wait $launcher || status=$?
    cat "$work/err"
    [[ $status -eq 0 ]] || fail "launcher exited $status"
    [[ $(grep -c "restarting it" "$work/err") -eq 3 ]] || fail "expected three restarts"
    check_delivery "$work/$name-restart"
    grep -q "resuming after step" "$work/$name-restart/logs/gn0.log" || fail "GN did not resume"
    continue
  fi
  if [[ $kind == equals-sim ]]; then
    "$bin/covernet" sim "$scenario" --out "$work/$name-sim" -q > /dev/null
    "$bin/covernet" run "$scenario" --out "$work/$name-run" -q
    check_delivery "$work/$name-run"
    cmp "$work/$name-sim/mscr.csv" "$work/$name-run/mscr.csv" || fail "$name: run and sim timelines differ"
    echo "  mscr.csv identical ($(wc -l < "$work/$name-run/mscr.csv") lines)"
  else
    "$bin/covernet" run "$scenario" --out "$work/$name-rt" --mode realtime --rate 2000 -q
    check_delivery "$work/$name-rt"
    [[ "$(field "$work/$name-rt" mode)" == '"realtime"' ]] || fail "mode not recorded"
  fi
  # Every process must have stopped cleanly and removed its shared memory.
  for log in "$work"/"$name"-*/logs/*.log; do
    grep -q "stopped after" "$log" || fail "$log: process did not stop cleanly"
  done
done
leftover=$(ls /dev/shm | grep -c fastrtps || true)
if [[ $kind == restart || $kind == child-dies ]]; then
  # After a SIGKILL the launcher removes the files no live process holds, as
  # far as it can tell (Fast DDS 2.9 can also hang deleting a participant whose
  # peer was killed, and is then killed itself); this namespace's private
  # /dev/shm goes away with the test. Reported, not failed.
  echo "  shared-memory files left: $leftover"
else
  [[ "$leftover" -eq 0 ]] || fail "$leftover Fast DDS shared-memory files left behind"
fi
echo "PASS"
