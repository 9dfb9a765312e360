#!/usr/bin/env bash
# Usage: netns_mode_test.sh BIN_DIR SCENARIO [OUTAGE_BANDWIDTH_SCENARIO]
# Must run inside netns_run.sh as root. `covernet run --netns` with the
# scenario's real packet loss (30 % on SN-GN and GN-gateway):
#   - refuses to start without privileges, with a clear message, leaving nothing;
#   - in lockstep writes the same mscr.csv as `covernet sim`, delivers every
#     report exactly once and reaches MSCR 1, with peer discovery and with a
#     Discovery Server, while the nft rules really drop packets;
#   - removes a crashed run's leftover namespace, and leaves no namespaces,
#     veths, nft tables or shared-memory files behind, also after SIGINT;
#   - with a bandwidth cap and a real outage (third scenario), still sim's timeline,
#     with the DDS heartbeat slowed to what the cap affords;
#   - `covernet run --no-spawn` with the agents started separately gives sim's timeline;
#   - prints the wall-time cost of the loss against the same mission at 0 %.
set -euo pipefail
bin=$1; scenario=$2; outage_scenario=${3:-}
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
chmod 755 "$work"
PATH="$PATH:/usr/sbin:/sbin"

check_clean() {
  local what=$1
  check_no_netns_left "$what"
  [[ -z "$(nft list tables)" ]] || fail "$what: nft tables left: $(nft list tables)"
  check_shm_left "$what" 0
  ! pgrep -f "covernet-(sn|gn|gateway|ground-station) |fast-discovery-server" > /dev/null ||
    fail "$what: processes left"
}
wall() { field "$1" wall_s; }

echo "== without privileges"
# uid 65534 gets its own world-readable copies of covernet and the scenario:
# the checkout may live in a folder only its owner can enter (a 0700 home or
# mktemp -d), and this case is about the privileges, not about that folder.
mkdir -m 777 "$work/nobody"
ln "$bin/covernet" "$work/nobody/covernet" 2> /dev/null || install -m 755 "$bin/covernet" "$work/nobody/covernet"
install -m 644 "$scenario" "$work/nobody/scenario.yaml"
status=0
setpriv --reuid=65534 --regid=65534 --clear-groups \
  "$work/nobody/covernet" run "$work/nobody/scenario.yaml" --netns --out "$work/nobody/run" -q 2> "$work/err" ||
  status=$?
cat "$work/err"
[[ $status -ne 0 ]] || fail "--netns without privileges exited 0"
grep -q "needs root" "$work/err" || fail "no clear message without privileges"
check_clean "unprivileged"

echo "== sim (the reference)"
"$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null

# A crashed launcher's namespace: its pid is not running.
ip netns add covernet-999999-sn0

run_netns() {  # NAME ARGS...: a --netns run, checked against sim
  local name=$1; shift
  "$bin/covernet" run "$scenario" --netns --out "$work/$name" "$@" > /dev/null 2> "$work/$name.err" ||
    { cat "$work/$name.err"; fail "$name: run failed"; }
  check_delivery "$work/$name"
  cmp "$work/sim/mscr.csv" "$work/$name/mscr.csv" || fail "$name: timeline differs from sim"
  dropped=$(sed -nE 's/.*real links dropped ([0-9]+) packets.*/\1/p' "$work/$name.err")
  echo "  $name: generated $(field "$work/$name" generated), delivered $(field "$work/$name" delivered)," \
       "mscr.csv identical to sim, $dropped packets dropped, wall $(wall "$work/$name") s"
  check_clean "$name"
}

echo "== --netns, 30 % packet loss, peer discovery"
run_netns loss30-peers
[[ "$dropped" -gt 0 ]] || fail "the loss rules dropped nothing"
echo "== --netns, 30 % packet loss, Discovery Server"
run_netns loss30-server --discovery server
[[ "$dropped" -gt 0 ]] || fail "the loss rules dropped nothing"
grep -q . "$work/loss30-server/logs/discovery-server.log" || fail "no Discovery Server log"

echo "== --netns, 0 % packet loss (the wall-time baseline)"
sed -E '/packet_loss/d; s/^links:$//' "$scenario" > "$work/lossfree.yaml"
saved=$scenario; scenario=$work/lossfree.yaml
run_netns loss0-peers
[[ "$dropped" -eq 0 ]] || fail "loss-free run dropped $dropped packets"
scenario=$saved
awk -v a="$(wall "$work/loss30-peers")" -v b="$(wall "$work/loss0-peers")" \
  'BEGIN { printf "  wall time 30 %% loss / 0 %% loss: %.2f s / %.2f s = %.2f\n", a, b, a / b }'

if [[ -n $outage_scenario ]]; then
  echo "== --netns, bandwidth cap and a real outage"
  "$bin/covernet" sim "$outage_scenario" --out "$work/sim-outage" -q > /dev/null
  saved=$scenario; scenario=$outage_scenario
  mv "$work/sim" "$work/sim-loss"; mv "$work/sim-outage" "$work/sim"
  run_netns outage-bandwidth
  [[ "$dropped" -gt 0 ]] || fail "the bandwidth and outage rules dropped nothing"
  # At a 10 ms heartbeat the heartbeats and acknowledgements alone overran the
  # 20 kB/s cap and the run took minutes (link_heartbeat.hpp).
  grep -q "DDS heartbeat 40 ms" "$work/outage-bandwidth.err" || fail "no 40 ms heartbeat for the 20 kB/s links"
  mv "$work/sim" "$work/sim-outage"; mv "$work/sim-loss" "$work/sim"
  scenario=$saved
fi

echo "== --no-spawn: the clock alone, agents started by hand (the several-machines set-up)"
mkdir -p "$work/nospawn/logs"
"$bin/covernet" run "$scenario" --no-spawn --domain 42 --out "$work/nospawn" -q > /dev/null 2> "$work/err" &
clock=$!
for id in sn0 sn1 sn2 sn3 gn0 gateway ground_station; do
  case $id in sn*) exe=covernet-sn;; gn*) exe=covernet-gn;; ground_station) exe=covernet-ground-station;; *) exe=covernet-$id;; esac
  # Each reads its clock key from the folder the clock writes (waiting for it if need be).
  COVERNET_DOMAIN=42 COVERNET_CLOCK_KEY_DIR="$work/nospawn/clock-keys" "$bin/$exe" --scenario "$scenario" --id $id --run-dir "$work/nospawn" --mode lockstep \
    > "$work/nospawn/logs/$id.log" 2>&1 &
done
status=0; wait $clock || status=$?
wait
[[ $status -eq 0 ]] || { cat "$work/err"; fail "--no-spawn clock exited $status"; }
check_delivery "$work/nospawn"
cmp "$work/sim/mscr.csv" "$work/nospawn/mscr.csv" || fail "--no-spawn timeline differs from sim"
[[ $(stat -c %a "$work/nospawn/clock-keys/sn0.key") == 600 ]] || fail "--no-spawn: sn0.key is not 0600"
echo "  no-spawn: mscr.csv identical to sim"

echo "== SIGINT mid-run"
"$bin/covernet" run "$scenario" --netns --out "$work/interrupted" -q > /dev/null 2> "$work/err" &
launcher=$!
wait_for 120 "the mission's first MSCR row" at_least_rows "$work/interrupted" 2
[[ -n "$(ip netns list)" ]] || fail "no namespaces while running"
kill -INT $launcher
status=0; wait $launcher || status=$?
[[ $status -ne 0 ]] || fail "interrupted run exited 0"
grep -q "interrupted" "$work/err" || { cat "$work/err"; fail "launcher did not report the interruption"; }
check_clean "after SIGINT"
echo "PASS"
