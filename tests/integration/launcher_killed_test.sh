#!/usr/bin/env bash
# Usage: launcher_killed_test.sh [--netns] BIN_DIR SCENARIO
# Must run inside netns_run.sh (it starts DDS processes).
# `covernet run` killed with SIGKILL mid-mission can clean up nothing itself:
# every process it started must still be gone within 10 s (each child's
# death signal). With --netns (one namespace per process, and a Discovery
# Server in the ground station's): no process is left in any of the run's
# namespaces either, so the signal reached the agents and not only the
# `ip netns exec` they were started through.
set -euo pipefail
netns=()
if [[ $1 == --netns ]]; then netns=(--netns --discovery server); shift; fi
bin=$1; scenario=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# What `covernet run` starts: agents of every kind, and the Discovery Server.
started='covernet-(sn|gn|uav|gateway|ground-station|rope-camera) |fast-discovery-server'
count_started() { pgrep -c -f "$started" || true; }
none_started() { [[ $(count_started) -eq 0 ]]; }
# Processes in the network namespaces the run made (none without --netns).
in_run_namespaces() { for ns in $(ip netns list | sed -nE 's/^(covernet-[0-9]+-[^ ]+).*/\1/p'); do ip netns pids "$ns"; done; }
namespaces_empty() { [[ -z $(in_run_namespaces) ]]; }

none_started || fail "processes of another run are already here"
dir=$work/run
"$bin/covernet" run "$scenario" "${netns[@]}" --out "$dir" --no-dashboard -q > /dev/null 2> "$work/err" &
launcher=$!
# Mid-mission: the ground station has written MSCR rows, so every process runs.
wait_while_running $launcher 120 "the mission's first MSCR rows" at_least_rows "$dir" 3
logs=("$dir"/logs/*.log)
running=$(count_started)
[[ $running -eq ${#logs[@]} ]] || fail "$running processes running, but the launcher started ${#logs[@]} (logs)"
kill -KILL $launcher
status=0; wait $launcher || status=$?
cat "$work/err"
[[ $status -eq 137 ]] || fail "the launcher ended with status $status before it could be killed"
echo "  killed the launcher with $running processes running (${netns[*]:-one network})"

( wait_for 10 "every process of the killed launcher to end" none_started ) ||
  fail "left behind: $(pgrep -a -f "$started" || true)"
if [[ ${#netns[@]} -gt 0 ]]; then
  ( wait_for 10 "the run's namespaces to hold no process" namespaces_empty ) ||
    fail "processes left in the run's namespaces: $(in_run_namespaces)"
  # The next `covernet run --netns` would remove them; this test's /run/netns is its own.
  for ns in $(ip netns list | sed -nE 's/^(covernet-[0-9]+-[^ ]+).*/\1/p'); do ip netns del "$ns"; done
fi
echo "  no process left; shared-memory files the killed ones left: $(find /dev/shm -name '*fastrtps_*' | wc -l) (removed)"
rm -f /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_*
echo "PASS"
