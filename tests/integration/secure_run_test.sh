#!/usr/bin/env bash
# Usage: secure_run_test.sh attacks|capture BIN_DIR ROGUE SCENARIO
# Must run inside netns_run.sh (it starts DDS processes). docs/security.md, "Threat model".
#   attacks: a rogue participant (covernet-rogue-participant) against a running
#            mission. Plain mode: named "rogue", it sends envelopes claiming gn0
#            and gateway, stop ticks and finished step reports: each is dropped
#            and counted `impostor`. --secure: (a) without a certificate and
#            (b) with one of another CA it matches no endpoint; (c) with a valid
#            sn0 certificate it may not write clock ticks, and its envelopes and
#            step reports claiming gateway / gn0 are dropped and counted. In
#            every case mscr.csv equals `covernet sim` byte for byte. Bad key
#            material, and --secure with a Discovery Server (which Fast DDS 2.9
#            cannot secure), are refused (exit 2) before anything starts.
#   capture: on the bridge of `covernet run --netns`, a report coordinate's
#            bytes appear in plain mode and never with --secure.
set -euo pipefail
kind=$1; bin=$2; rogue=$3; scenario=$4
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
name=$(basename "$scenario" .yaml)
"$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null
"$bin/covernet" security init "$work/keys" --scenario "$scenario" > /dev/null

# run_with_rogue DIR "RUN ARGS" ROGUE ARGS...: the mission on domain 9, the
# rogue on the same domain from before the mission starts until it has ended.
run_with_rogue() {
  local dir=$1 run_args=$2
  shift 2
  COVERNET_DOMAIN=9 "$rogue" "$@" > "$dir.rogue" 2> "$dir.rogue-err" &
  local rogue_pid=$!
  wait_for 30 "the rogue" count_in "ready" "$dir.rogue" 1
  # shellcheck disable=SC2086
  status=0; "$bin/covernet" run "$scenario" --out "$dir" --domain 9 -q $run_args > /dev/null 2> "$dir.err" || status=$?
  kill -TERM $rogue_pid; wait $rogue_pid || fail "rogue failed: $(cat "$dir.rogue-err")"
  [[ $status -eq 0 ]] || { cat "$dir.err"; fail "$dir: launcher exited $status"; }
  cmp "$work/sim/mscr.csv" "$dir/mscr.csv" || fail "$dir: run and sim timelines differ"
  check_delivery "$dir"
}

# impostors DIR: the summary's top-level count of reason impostor.
impostors() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]+"/summary.json")).get("rejections", {}).get("impostor", 0))' "$1"; }
matched() { sed -n 's/^matched //p' "$1.rogue"; }

if [[ $kind == attacks ]]; then
  echo "== bad key material is refused before anything starts"
  cp -r "$work/keys" "$work/loose"
  chmod 644 "$work/loose/gn0/identity.key"
  status=0; "$bin/covernet" run "$scenario" --out "$work/refused" --secure "$work/loose" -q 2> "$work/refused.err" || status=$?
  [[ $status -eq 2 ]] || fail "a readable private key: exit $status, expected 2"
  grep -q "gn0/identity.key" "$work/refused.err" || fail "the refusal does not name the key: $(cat "$work/refused.err")"
  [[ ! -d $work/refused/logs ]] || fail "a run folder was made although the key material was refused"

  status=0; "$bin/covernet" run "$scenario" --out "$work/refused" --secure "$work/keys" --discovery server -q \
    2> "$work/refused.err" || status=$?
  [[ $status -eq 2 ]] || fail "--secure --discovery server: exit $status, expected 2 (Fast DDS 2.9 cannot secure it)"
  grep -q "Discovery Server does not work with DDS Security" "$work/refused.err" || fail "no reason given for the refusal"

  echo "== plain: a rogue named 'rogue' claims gn0, gateway and the clock"
  # Every step executed (same result): the mission lasts seconds, not under
  # one, so the rogue's writers surely match the agents' readers while it runs.
  run_with_rogue "$work/plain" "--every-step" --name rogue --claim gn0 --envelope-to gateway --tick-to sn0 --report-as gn0
  n=$(impostors "$work/plain"); [[ $n -gt 0 ]] || fail "plain: nothing counted impostor"
  python3 - "$work/plain/summary.json" << 'PY' || fail "plain: impostors not counted where they arrived"
import json, sys
s = json.load(open(sys.argv[1]))
for agent in ("gateway", "sn0", "clock"):
    assert s["agents"][agent]["rejections"]["impostor"] > 0, agent
PY
  echo "  plain: $n impostor samples dropped, rogue matched $(matched "$work/plain")"

  echo "== secure (a): a rogue without a certificate"
  run_with_rogue "$work/a" "--secure $work/keys" --name sn0 --claim gateway --envelope-to gn0 --tick-to sn0 --report-as gn0
  [[ $(matched "$work/a") -eq 0 ]] || fail "(a) an unauthenticated rogue matched $(matched "$work/a") endpoints"
  [[ $(impostors "$work/a") -eq 0 ]] || fail "(a) something of the rogue arrived"

  echo "== secure (b): a rogue with a certificate of another CA"
  "$bin/covernet" security init "$work/foreign" --scenario "$scenario" > /dev/null
  run_with_rogue "$work/b" "--secure $work/keys" --name sn0 --keys "$work/foreign" --as sn0 --claim gateway \
    --envelope-to gn0 --tick-to sn0 --report-as gn0
  [[ $(matched "$work/b") -eq 0 ]] || fail "(b) a foreign-CA rogue matched $(matched "$work/b") endpoints"
  [[ $(impostors "$work/b") -eq 0 ]] || fail "(b) something of the rogue arrived"

  echo "== secure (c): a rogue with sn0's valid certificate claims gateway and gn0"
  run_with_rogue "$work/c" "--secure $work/keys --every-step" --name sn0 --keys "$work/keys" --as sn0 --claim gateway \
    --envelope-to gn0 --tick-to sn0 --report-as gn0
  grep -q "refused covernet/clock_tick/sn0" "$work/c.rogue" || fail "(c) sn0's permissions let it write clock ticks"
  python3 - "$work/c/summary.json" << 'PY' || fail "(c) forged envelopes or reports not counted"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["agents"]["gn0"]["rejections"]["impostor"] > 0, "gn0"
assert s["agents"]["clock"]["rejections"]["impostor"] > 0, "clock"
PY
  echo "  (c): $(impostors "$work/c") impostor samples dropped"
  exit 0
fi

# capture: the needle is sn0's first report position as XCDR1 carries it
# (three little-endian doubles): the BFS plan starts at the centre of sn0's
# sub-area, (64, 64, 0) for the 256 m area split 2 x 2 of SCENARIO.
[[ $name == small-bfs-mobile ]] || fail "capture: the report position is known for small-bfs-mobile only"
needle=$(python3 -c 'import struct; print(struct.pack("<ddd", 64.0, 64.0, 0.0).hex())')
capture_run() {
  local dir=$1
  shift
  "$bin/covernet" run "$scenario" --netns --out "$dir" -q "$@" > /dev/null 2> "$dir.err" &
  local launcher=$! switch
  wait_while_running $launcher 60 "the switch namespace" bash -c "ip netns list | grep -- '-switch' > /dev/null"
  switch=$(ip netns list | sed -n 's/^\(covernet-[0-9]*-switch\).*/\1/p')
  ip netns exec "$switch" python3 "$(dirname "${BASH_SOURCE[0]}")/rtps_capture.py" all "$needle" "$dir.count" \
    > "$dir.capture" &
  local capture=$!
  status=0; wait $launcher || status=$?
  kill -TERM $capture; wait $capture || true
  [[ $status -eq 0 ]] || { cat "$dir.err"; fail "$dir: launcher exited $status"; }
  cmp "$work/sim/mscr.csv" "$dir/mscr.csv" || fail "$dir: run and sim timelines differ"
}
capture_run "$work/plain"
capture_run "$work/secure" --secure "$work/keys"
cat "$work/plain.capture" "$work/secure.capture"
[[ $(sed -n 's/^found //p' "$work/plain.capture") -gt 0 ]] || fail "plain mode: the report coordinates were not seen"
[[ $(sed -n 's/^messages //p' "$work/secure.capture") -gt 100 ]] || fail "secure mode: hardly any traffic captured"
[[ $(sed -n 's/^found //p' "$work/secure.capture") -eq 0 ]] || fail "secure mode: the report coordinates went in clear"
