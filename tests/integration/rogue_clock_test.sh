#!/usr/bin/env bash
# Usage: rogue_clock_test.sh BIN_DIR ROGUE SCENARIO AGENTS
# Must run inside netns_run.sh. Plain mode (no DDS Security): a rogue
# participant on the mission's domain (tests/integration/rogue_clock.cpp, no
# clock key) forges ticks with stop=true, a far-future step and an older step,
# sends genuine earlier ticks again, and forges step reports in every agent's
# name and in no agent's, at every step of a lockstep run. The run ends
# normally, equals `covernet sim` byte for byte, delivers every report once at
# MSCR 1, and summary.json counts the forged ticks as forged_tick (the rogue
# takes the clock's participant name, so only the MAC stops them) and the
# step reports written in other agents' names as impostor.
set -euo pipefail
bin=$1; rogue=$2; scenario=$3; agents=$4
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=23

echo "== sim (the reference)"
"$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null

echo "== lockstep run with a rogue clock on its domain"
COVERNET_DOMAIN=$domain "$rogue" --agents "$agents" > "$work/rogue.out" 2> "$work/rogue.err" &
rogue_pid=$!
wait_while_running $rogue_pid 30 "the rogue's participant" count_in "^ready$" "$work/rogue.out" 1
status=0
"$bin/covernet" run "$scenario" --domain $domain --out "$work/run" -q > /dev/null 2> "$work/run.err" || status=$?
kill -TERM $rogue_pid
wait $rogue_pid || fail "the rogue exited $?: $(cat "$work/rogue.err")"
cat "$work/rogue.out"
[[ $status -eq 0 ]] || { cat "$work/run.err"; fail "the attacked run exited $status"; }
bursts=$(sed -n 's/^bursts //p' "$work/rogue.out")
[[ $bursts -ge 3 ]] || fail "the rogue attacked only $bursts steps: the test proves nothing"
[[ $(sed -n 's/^replayed_ticks //p' "$work/rogue.out") -ge 1 ]] || fail "the rogue replayed no genuine tick"

check_delivery "$work/run"
cmp "$work/sim/mscr.csv" "$work/run/mscr.csv" || fail "the attacked run's mscr.csv differs from sim's"
forged=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("rejections", {}).get("forged_tick", 0))' \
  "$work/run/summary.json")
[[ $forged -gt 0 ]] || fail "summary.json counts no forged_tick"
others=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])).get("rejections", {}); r.pop("forged_tick", None); r.pop("impostor", None); print(sum(r.values()))' \
  "$work/run/summary.json")
[[ $others -eq 0 ]] || fail "the agents rejected $others inputs for other reasons than forged_tick and impostor: $(cat "$work/run/summary.json")"
echo "  attacked run: $bursts steps attacked, $forged forged clock messages counted, mscr.csv identical to sim"
echo "PASS"
