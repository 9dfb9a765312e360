#!/usr/bin/env bash
# Usage: dashboard_api_test.sh BIN_DIR SCENARIO
# Must run inside netns_run.sh (it starts DDS processes).
# While a mission runs, /api/state and /events answer on loopback; the page is
# read-only; the recorded event log replays to the run's own summary; the
# dashboard does not change the results (mscr.csv equals `covernet sim`'s);
# --no-dashboard serves nothing; a bad --http is rejected with exit 2.
set -euo pipefail
bin=$1; scenario=$2
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
fail() {  # this test's own: the ground station's log says most
  echo "FAIL: $*" >&2
  for log in "$work"/*/logs/ground_station.log; do [[ -f $log ]] && { echo "--- $log"; tail -n 12 "$log"; }; done >&2
  exit 1
}
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

status=0
"$bin/covernet" run "$scenario" --out "$work/bad" --http localhost:http -q 2> "$work/bad.err" || status=$?
[[ $status -eq 2 ]] || fail "bad --http: exit $status, expected 2"
grep -q "port must be a number" "$work/bad.err" || fail "bad --http: no reason given: $(cat "$work/bad.err")"

"$bin/covernet" run "$scenario" --out "$work/run" --http 127.0.0.1:8470 --dashboard-linger 15 -q \
  > "$work/run.out" 2> "$work/run.err" &
launcher=$!
wait_for 60 "the ground station's dashboard address" test -s "$work/run/dashboard/address"
url=$(cat "$work/run/dashboard/address")
[[ $url == http://127.0.0.1:8470/ ]] || fail "dashboard at $url, expected http://127.0.0.1:8470/"
curl -sfN --max-time 1 "${url}events" > "$work/events.txt" || true
grep -q "^event: snapshot" "$work/events.txt" || fail "/events did not start with a snapshot: $(head -c 300 "$work/events.txt")"
curl -sf "${url}api/state" > "$work/state.json" || fail "GET /api/state failed"
[[ $(json "$work/state.json" 'd["mode"]') == live ]] || fail "state mode is not live"
[[ $(json "$work/state.json" 'd["mission"]["kind"]') == area ]] || fail "state has no area mission"
code=$(curl -s -o /dev/null -w '%{http_code}' -X POST -d '{}' "${url}api/state")
[[ $code == 405 ]] || fail "POST answered $code, expected 405 (read-only)"
curl -sf "${url}" > "$work/page.html" || fail "GET / failed"
grep -q '<script src="dashboard.js">' "$work/page.html" || fail "GET / is not the page"
wait $launcher || fail "covernet run failed: $(tail -5 "$work/run.err")"
grep -q "dashboard at http://127.0.0.1:8470/" "$work/run.err" || fail "covernet run did not print the address"

log=$work/run/dashboard/events.jsonl
[[ -s $log ]] || fail "no event log"
[[ $(tail -1 "$log" | python3 -c 'import json,sys; print(json.load(sys.stdin)["kind"])') == end ]] \
  || fail "the event log does not end with the mission's end"
"$bin/covernet" replay "$work/run" --http 127.0.0.1:8471 --for 20 > "$work/replay.out" 2>&1 &
replay=$!
replay_state() { curl -sf http://127.0.0.1:8471/api/state > "$work/replay.json" 2> /dev/null; }
wait_for 30 "covernet replay to serve /api/state" replay_state
kill -TERM $replay; wait $replay || fail "covernet replay did not stop cleanly"
[[ $(json "$work/replay.json" 'd["mode"]') == replay ]] || fail "replay state mode"
final=$(json "$work/run/summary.json" 'd["final_mscr"]')
[[ $(json "$work/replay.json" 'd["mscr"]["mscr"]') == "$final" ]] || fail "replayed MSCR differs from the summary's $final"
for counter in generated delivered duplicates_dropped retransmissions; do
  want=$(json "$work/run/summary.json" "d['$counter']")
  got=$(json "$work/replay.json" "sum(c['$counter'] for c in d['counters'].values())")
  [[ $got == "$want" ]] || fail "replayed $counter $got, summary $want"
done
echo "  replay matches the summary: MSCR $final"

"$bin/covernet" sim "$scenario" --out "$work/sim" > /dev/null
cmp "$work/run/mscr.csv" "$work/sim/mscr.csv" || fail "with the dashboard, run's mscr.csv differs from sim's"

"$bin/covernet" run "$scenario" --out "$work/off" --no-dashboard -q > /dev/null 2> "$work/off.err" || fail "--no-dashboard run failed"
[[ ! -e $work/off/dashboard/address ]] || fail "--no-dashboard still served"
[[ -s $work/off/dashboard/events.jsonl ]] || fail "--no-dashboard recorded no events"
! grep -q "dashboard at" "$work/off.err" || fail "--no-dashboard printed an address"
echo "PASS"
