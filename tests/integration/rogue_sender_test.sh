#!/usr/bin/env bash
# Usage: rogue_sender_test.sh BIN_DIR ROGUE SCENARIO AS TO [FLOOD]
# Must run inside netns_run.sh. Plain mode (no DDS Security): a rogue
# participant named like agent AS (tests/integration/rogue_sender.cpp, so the
# plain-mode sender check lets it speak as AS) sends TO copies of AS's
# envelopes under the (sender, seq) pairs AS uses next, before AS does. TO
# takes only what the clock vouched for (docs/security.md#envelopes-vouched-by-the-clock):
# the run ends normally, mscr.csv equals `covernet sim` byte for byte, every
# agent's counters equal sim's but for TO's `unvouched_envelope` rejections,
# and summary.json counts those (and nothing as impostor: the name is AS's).
# FLOOD: the rogue also runs FLOOD more participants under AS's name that fill
# the places of AS's first envelopes to TO when their histories get there
# first; TO then reads the senders' histories again once the clock has
# vouched for them (its log says so, and so does this test) and the same holds.
set -euo pipefail
bin=$1; rogue=$2; scenario=$3; as=$4; to=$5; flood=${6:-0}
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=24

echo "== sim (the reference)"
# Every step executed, in sim and run alike (the same result): a mission
# of ~2 s under load once ended before the rogue's writer was matched with
# TO's reader, and TO counted no forgery.
"$bin/covernet" sim "$scenario" --every-step --out "$work/sim" -q > /dev/null

echo "== lockstep run with a rogue named $as sending $to forged envelopes"
COVERNET_DOMAIN=$domain "$rogue" --as "$as" --to "$to" --flood "$flood" > "$work/rogue.out" 2> "$work/rogue.err" &
rogue_pid=$!
wait_while_running $rogue_pid 30 "the rogue's participant" count_in "^ready$" "$work/rogue.out" 1
status=0
"$bin/covernet" run "$scenario" --every-step --domain $domain --out "$work/run" -q > /dev/null 2> "$work/run.err" ||
  status=$?
kill -TERM $rogue_pid
wait $rogue_pid || fail "the rogue exited $?: $(cat "$work/rogue.err")"
cat "$work/rogue.out"
[[ $status -eq 0 ]] || { cat "$work/run.err"; fail "the attacked run exited $status"; }
forged=$(sed -n 's/^forged //p' "$work/rogue.out")
[[ $forged -ge 10 ]] || fail "the rogue forged only $forged envelopes: the test proves nothing"
if [[ $flood -gt 0 ]]; then
  # Whether the flood's histories reach TO before AS's first envelope is up
  # to discovery (about half the runs on the 2-core machine); either way the
  # result must equal sim's.
  if grep -q "reading the senders' histories again" "$work/run/logs/$to.log"; then
    echo "  the flood filled $as's first contact with $to: $to read the histories again"
  else
    echo "  the flood came after $as's first envelope to $to this time (no refetch needed)"
  fi
fi

check_delivery "$work/run"
cmp "$work/sim/mscr.csv" "$work/run/mscr.csv" || fail "the attacked run's mscr.csv differs from sim's"
python3 - "$work/sim/summary.json" "$work/run/summary.json" "$to" << 'PY' || fail "the attacked run's summary differs from sim's"
import json, sys
sim, run = (json.load(open(p)) for p in sys.argv[1:3])
to = sys.argv[3]
for key in ("sim_end", "steps_executed", "generated", "delivered", "duplicates_dropped"):
    assert sim[key] == run[key], f"{key}: sim {sim[key]}, run {run[key]}"
unvouched = run["agents"][to].get("rejections", {}).get("unvouched_envelope", 0)
assert unvouched > 0, f"{to} counts no unvouched_envelope"
assert run.get("rejections", {}).get("unvouched_envelope") == unvouched, "not in the top-level rejections"
assert run.get("rejections", {}).get("impostor", 0) == 0, "the rogue has the sender's name: no impostor"
for agent, counters in sim["agents"].items():
    got = dict(run["agents"][agent])
    if agent == to:
        got["rejected"] -= unvouched
        reasons = dict(got.get("rejections", {}))
        reasons.pop("unvouched_envelope")
        if reasons:
            got["rejections"] = reasons
        else:
            got.pop("rejections")
    assert got == counters, f"{agent}: sim {counters}, run {got}"
print(f"  {to} dropped {unvouched} unvouched envelopes; every agent's counters otherwise equal sim's")
PY
echo "PASS"
