#!/usr/bin/env bash
# Usage: scatter_run_test.sh [--netns] BIN_DIR SCENARIO...
# Must run inside netns_run.sh (it starts DDS processes). With --netns every
# process is its own host (`covernet run --netns`, UDP between namespaces), with
# the same results, and no namespace is left behind.
# For each scatter scenario, `covernet run` (lockstep, one process per drone
# plus the ground station) must record every drop and write the same
# scatter_run.csv and summary.json as `covernet sim`, byte for byte, except the
# lines that describe the execution itself (mode, processes, wall_s and the
# ground station's re-plan wall times, replan_*).
# A scenario with kill faults must also have each target killed, restarted and
# resumed from its store.
# The run has its dashboard on (the default): results unchanged, and its
# event log holds one drop event per recorded drop (since the station's last
# start) and ends with the end.
set -euo pipefail
run_flags=()
if [[ ${1:-} == --netns ]]; then run_flags=(--netns); shift; fi
bin=$1; shift
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
execution_lines='^  "(mode|processes|wall_s|replan_[a-z0-9_]+)": '

for scenario in "$@"; do
  name=$(basename "$scenario" .yaml)
  echo "== $name"
  "$bin/covernet" sim "$scenario" --out "$work/$name-sim" -q > /dev/null
  "$bin/covernet" run "$scenario" "${run_flags[@]}" --out "$work/$name-run" -q > "$work/$name-run.out" 2> "$work/$name-run.err" ||
    { cat "$work/$name-run.err"; fail "$name: launcher failed"; }
  cat "$work/$name-run.out" "$work/$name-run.err"
  for target in $(sed -nE 's/.*action: kill, target: ([a-z_0-9]+),.*/\1/p' "$scenario"); do
    grep -Eq "fault [0-9]+: kill $target\$" "$work/$name-run.err" || fail "$name: $target was not killed"
    grep -Eq "fault [0-9]+: restart $target\$" "$work/$name-run.err" || fail "$name: $target was not restarted"
    grep -q "resuming after step" "$work/$name-run/logs/$target.log" || fail "$name: $target did not resume"
  done
  sensors=$(field "$work/$name-run" sensors)
  [[ "$(field "$work/$name-run" drops_recorded)" == "$sensors" ]] || fail "$name: not every drop recorded"
  [[ "$(field "$work/$name-run" drops_made)" == "$sensors" ]] || fail "$name: drones made $(field "$work/$name-run" drops_made) drops"
  [[ "$(field "$work/$name-run" mode)" == '"lockstep"' ]] || fail "$name: mode not recorded"
  # The station's re-plans reach summary.json: at least one (a restarted
  # station counts its own), each a positive, finite wall time.
  awk -v n="$(field "$work/$name-run" replan_plans)" -v m="$(field "$work/$name-run" replan_max_ms)" \
    -v s="$sensors" 'BEGIN { exit !(n >= 1 && n <= s && m > 0 && m < 1e9) }' ||
    fail "$name: re-plan latency missing or implausible in summary.json"
  [[ $(($(wc -l < "$work/$name-run/scatter_run.csv") - 1)) -eq "$sensors" ]] || fail "$name: scatter_run.csv rows"
  cmp "$work/$name-sim/scatter_run.csv" "$work/$name-run/scatter_run.csv" || fail "$name: run and sim drops differ"
  cmp <(grep -Ev "$execution_lines" "$work/$name-sim/summary.json") \
      <(grep -Ev "$execution_lines" "$work/$name-run/summary.json") || fail "$name: run and sim summaries differ"
  cmp "$work/$name-sim/scatter_map.svg" "$work/$name-run/scatter_map.svg" || fail "$name: maps differ"
  events=$work/$name-run/dashboard/events.jsonl
  # A restarted station appends a fresh mission event and the drops it
  # restored (DashboardState starts the drops over there), so count from the
  # last mission event on.
  last_life=$(tac "$events" | sed '/"kind":"mission"/q')
  [[ $(grep -c '"kind":"drop"' <<< "$last_life") -eq "$sensors" ]] || fail "$name: $events has not one drop event per drop"
  [[ $(tail -n 1 "$events") == *'"kind":"end"'* ]] || fail "$name: $events does not end with the mission's end"
  echo "  $sensors drops recorded; scatter_run.csv, summary.json and scatter_map.svg equal sim; $sensors drop events"
  for log in "$work/$name-run"/logs/*.log; do
    grep -q "stopped after" "$log" || fail "$log: process did not stop cleanly"
  done
  if grep -q "faults:" "$scenario"; then killed=1; fi  # see check_shm_left
done
check_shm_left scatter "${killed:-0}"
[[ ${#run_flags[@]} -eq 0 ]] || check_no_netns_left scatter
echo "PASS"
