#!/usr/bin/env bash
# Usage: ropeway_run_test.sh [--netns] BIN_DIR SCENARIO...
# Must run inside netns_run.sh (it starts DDS processes). With --netns every
# process is its own host (`covernet run --netns`, UDP between namespaces), with
# the same results, and no namespace is left behind.
# For each ropeway scenario, `covernet run` (lockstep, one covernet-rope-camera
# per rope plus gateway and ground station) must deliver every observation of
# the live cameras and write the same coverage.csv, coverage.json and
# summary.json as `covernet sim`, byte for byte, except the lines that describe
# the execution itself (mode, processes, wall_s). A scenario that kills a
# camera for good must show the loss, report coverage before and after it,
# and keep every monitoring point of the dead camera's merged points covered
# (C_u > 0) after it; it runs with --no-dashboard (nothing served, the event
# log still recorded), the others with the dashboard served (its address
# printed); either way run equals sim.
set -euo pipefail
run_flags=()
if [[ ${1:-} == --netns ]]; then run_flags=(--netns); shift; fi
bin=$1; shift
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
execution_lines='^  "(mode|processes|wall_s)": '
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

for scenario in "$@"; do
  name=$(basename "$scenario" .yaml)
  echo "== $name"
  dashboard=(--http 127.0.0.1:0)
  if grep -q "target: cam" "$scenario"; then dashboard=(--no-dashboard); fi
  "$bin/covernet" sim "$scenario" --out "$work/$name-sim" -q > "$work/$name-sim.out"
  "$bin/covernet" run "$scenario" "${run_flags[@]}" --out "$work/$name-run" -q "${dashboard[@]}" > "$work/$name-run.out" 2> "$work/$name-run.err" \
    || { cat "$work/$name-run.err" >&2; fail "$name: covernet run failed"; }
  cat "$work/$name-run.out"
  run=$work/$name-run
  rows=$(( $(wc -l < "$run/coverage.csv") - 1 ))
  [[ $(grep -c '"kind":"coverage"' "$run/dashboard/events.jsonl") -ge $rows ]] \
    || fail "$name: the dashboard's event log lacks coverage rows"
  if [[ ${dashboard[0]} == --http ]]; then
    grep -q "covernet run: dashboard at http://127.0.0.1:" "$work/$name-run.err" || fail "$name: no dashboard address printed"
  else
    [[ ! -e $run/dashboard/address ]] || fail "$name: --no-dashboard still served"
  fi
  [[ "$(json "$run/summary.json" 'd["mode"]')" == lockstep ]] || fail "$name: mode not recorded"
  [[ "$(json "$run/summary.json" 'd["observations_delivered"] > 0')" == True ]] || fail "$name: no observations"
  [[ $(wc -l < "$run/coverage.csv") -gt 2 ]] || fail "$name: coverage.csv has no rows"
  cmp "$work/$name-sim/coverage.csv" "$run/coverage.csv" || fail "$name: run and sim coverage.csv differ"
  cmp "$work/$name-sim/coverage.json" "$run/coverage.json" || fail "$name: run and sim coverage.json differ"
  cmp <(grep -Ev "$execution_lines" "$work/$name-sim/summary.json") \
      <(grep -Ev "$execution_lines" "$run/summary.json") || fail "$name: run and sim summaries differ"
  echo "  coverage.csv, coverage.json and summary.json equal sim"
  if grep -q "target: cam" "$scenario"; then
    [[ "$(json "$run/coverage.json" 'len(d["lost"])')" == 1 ]] || fail "$name: the loss is not recorded"
    dead=$(json "$run/coverage.json" 'd["failure"]["camera"]')
    points=$(json "$run/coverage.json" 'len(d["failure"]["after"]["dead_camera_points"])')
    [[ $points -gt 0 ]] || fail "$name: $dead watched no points"
    [[ "$(json "$run/coverage.json" 'all(p["coverage"] > 0 for p in d["failure"]["after"]["dead_camera_points"])')" == True ]] \
      || fail "$name: a point of $dead's merged points went uncovered after the failure"
    grep -q "DDS liveliness of $dead lost" "$work/$name-run.out" "$work/$name-run.err" || fail "$name: the clock did not see $dead's liveliness lost"
    grep -q "^lost     $dead" "$work/$name-run.out" || fail "$name: the printed summary does not show the loss"
    grep -q "^before " "$work/$name-run.out" && grep -q "^after " "$work/$name-run.out" \
      || fail "$name: the printed summary lacks coverage before and after the failure"
    echo "  $dead lost; its $points points keep C_u > 0 after the failure (min $(json "$run/coverage.json" 'd["failure"]["after"]["dead_camera_points_min"]'))"
  fi
  for log in "$run"/logs/*.log; do
    case $log in */cam1.log) grep -q "target: cam1" "$scenario" && continue ;; esac
    grep -q "stopped after" "$log" || fail "$log: process did not stop cleanly"
  done
done
killed=0
grep -qs "action: kill" "$@" && killed=1  # a camera SIGKILLed by the scenario
check_shm_left ropeway $killed
[[ ${#run_flags[@]} -eq 0 ]] || check_no_netns_left ropeway
echo "PASS"
