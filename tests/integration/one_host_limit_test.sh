#!/usr/bin/env bash
# Usage: one_host_limit_test.sh BIN_DIR SCENARIO
# Must run inside netns_run.sh (should the check ever fail, the processes it
# would start stay in private namespaces).
# SCENARIO needs more processes than one host holds. `covernet run`, also
# with --netns, exits 2 naming the count, the limit and the way out, before
# it makes its run folder or starts a process. `--no-spawn` (the clock here,
# the agents on other hosts) is the way out, so it is not refused; and
# `covernet sim`, one process, runs the mission.
set -euo pipefail
bin=$1; scenario=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

none_started() { ! pgrep -f "covernet-(sn|gn|gateway|ground-station) |fast-discovery-server" > /dev/null; }

for mode in one-network netns; do
  flags=()
  if [[ $mode == netns ]]; then flags=(--netns); fi
  out=$work/run-$mode
  status=0
  timeout 60 "$bin/covernet" run "$scenario" "${flags[@]}" --out "$out" -q > /dev/null 2> "$work/err" || status=$?
  cat "$work/err"
  [[ $status -eq 2 ]] || fail "$mode: exit $status, expected 2 (bad input)"
  grep -q "needs 260 .* (259 agent processes and the launcher's clock)" "$work/err" ||
    fail "$mode: the count is not named"
  if [[ $mode == netns ]]; then
    grep -q "more than the 254 the --netns subnet" "$work/err" || fail "$mode: the limit is not named"
  else
    grep -q "more than the 120 one host runs in one domain" "$work/err" || fail "$mode: the limit is not named"
  fi
  grep -q "run it across several hosts: .*Discovery Server.*docs/deploy.md" "$work/err" ||
    fail "$mode: the way out is not named"
  [[ ! -e $out ]] || fail "$mode: the refused run made its folder"
  none_started || fail "$mode: the refused run started processes"
  [[ -z $(ip netns list) ]] || fail "$mode: the refused run made namespaces"
done

# --no-spawn gets past the check: it makes the run folder and waits for agents.
"$bin/covernet" run "$scenario" --no-spawn --out "$work/clock" -q > /dev/null 2> "$work/err" &
clock=$!
wait_while_running $clock 30 "the --no-spawn clock's run folder" test -d "$work/clock/logs"
kill -TERM $clock
wait $clock || true
none_started || fail "--no-spawn started agents"

timeout 300 "$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null || fail "covernet sim refused or failed"
[[ $(field "$work/sim" final_mscr) == "1.0" ]] || fail "sim: final MSCR $(field "$work/sim" final_mscr)"
echo "  refused by run (exit 2, before starting anything); sim: $(mscr_rows "$work/sim") MSCR rows, final 1.0"
echo "PASS"
