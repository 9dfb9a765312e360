#!/usr/bin/env bash
# Usage: several_hosts_test.sh BIN_DIR SOURCE_DIR SCENARIO [--secure]
# Must run inside netns_run.sh as root. A drill of docs/deploy.md "Several
# machines", step by step, with one network namespace standing in for each
# machine (joined by a bridge, addresses from the doc's examples):
#   - the systemd units, pointed at this build, pass `systemd-analyze verify`;
#   - every machine gets deploy/fastdds/covernet-lan-client.xml with its own
#     address and the ground station's filled in, and the env file made from
#     deploy/systemd/covernet.env.example;
#   - the Discovery Server, the agents and the ground station run the exact
#     ExecStart command lines of the units; the clock runs `covernet run
#     --no-spawn` on the ground station's machine;
#   - the GN is killed mid-mission and started again with its unit's
#     ExecStart (what Restart=on-failure does), and resumes from its store;
#   - the mission gives sim's timeline, delivers every report once, uses the
#     UDP ports the doc lists and no shared memory.
# With --secure, docs/security.md's deployment: `covernet security init`, one
# `security export --id` bundle per machine (checked there with `security
# check`), COVERNET_SECURITY_DIR in each env file, discovery by initial peers
# (deploy/fastdds/covernet-lan-peers.xml) and no Discovery Server, and the
# clock's `covernet run --no-spawn --secure`.
set -euo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd); scenario=$(cd "$(dirname "$3")" && pwd)/$(basename "$3")
secure=${4:-}
[[ -z $secure || $secure == --secure ]] || { echo "unknown option $secure" >&2; exit 2; }
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
PATH="$PATH:/usr/sbin:/sbin"
units=$src/deploy/systemd
hosts=(sn0 sn1 sn2 sn3 gn0 gateway ground_station)
gs_address=192.0.2.10   # the doc's ground station machine
etc=$work/etc; var=$work/var
mkdir -p "$etc" "$var"
# The units' ExecStart lines are shell words and sed replacements: they get
# this build through a link whose path has no spaces (the checkout's may).
ln -s "$bin" "$work/bin"
unit_bin=$work/bin
cp "$scenario" "$etc/mission.yaml"

address_of() {  # the agents get .21, .22, ... like the doc's example machine
  local i
  [[ $1 == ground_station ]] && { echo $gs_address; return; }
  for i in "${!hosts[@]}"; do [[ ${hosts[$i]} == "$1" ]] && { echo "192.0.2.$((21 + i))"; return; }; done
}

# A unit's ExecStart, continuation lines joined, pointed at this build and this drill's folders.
exec_start() {  # UNIT_FILE INSTANCE
  sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$1" | sed -n 's/^ExecStart=//p' |
    sed -e "s|/usr/local/bin|$unit_bin|g; s|/etc/covernet|$etc|g; s|/var/lib/covernet|$var|g; s|%i|$2|g"
}

echo "== systemd units (systemd-analyze verify, pointed at this build)"
mkdir -p "$work/units"
for unit in covernet-ground-station.service covernet-discovery-server.service; do
  sed -e "s|/usr/local/bin|$unit_bin|g" "$units/$unit" > "$work/units/$unit"
done
sed -e "s|/usr/local/bin|$unit_bin|g" "$units/covernet-agent@.service" > "$work/units/covernet-agent@.service"
cp "$work/units/covernet-agent@.service" "$work/units/covernet-agent@sn0.service"
(cd "$work/units" && systemd-analyze verify --man=no ./covernet-ground-station.service \
   ./covernet-discovery-server.service ./covernet-agent@sn0.service) > "$work/verify.log" 2>&1 ||
  { cat "$work/verify.log"; fail "systemd-analyze verify failed"; }
# verify exits 0 on some warnings; any line it prints is a finding.
grep -v "^$" "$work/verify.log" && fail "systemd-analyze verify reported the lines above"
echo "  3 units verified"

echo "== one namespace per machine, joined by a bridge"
cleanup_hosts() {
  for h in "${hosts[@]}"; do ip netns del "m-$h" 2>/dev/null || true; done
  ip link del br-drill 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup_hosts EXIT
ip link add br-drill type bridge
ip link set br-drill up
for i in "${!hosts[@]}"; do
  h=${hosts[$i]}
  ip netns add "m-$h"
  ip link add "v$i" type veth peer name eth0 netns "m-$h"
  ip link set "v$i" master br-drill up
  ip -n "m-$h" addr add "$(address_of "$h")/24" dev eth0
  ip -n "m-$h" link set eth0 up
  ip -n "m-$h" link set lo up
done

# The peers profile's example list, replaced by one locator per machine.
peers_profile() {  # HOST
  local peers="" h
  for h in "${hosts[@]}"; do peers+="            <locator><udpv4><address>$(address_of "$h")</address></udpv4></locator>\n"; done
  sed -e '/^ *<initialPeersList>/,/^ *<\/initialPeersList>/{/<locator>/d}' \
      -e "s|^\( *\)<initialPeersList>|\1<initialPeersList>\n${peers%\\n}|" \
      -e "s/192\.0\.2\.21/$(address_of "$1")/g" "$src/deploy/fastdds/covernet-lan-peers.xml"
}

if [[ -n $secure ]]; then
  echo "== key material: init once, one exported bundle per machine (docs/security.md)"
  "$bin/covernet" security init "$work/keys" --scenario "$etc/mission.yaml" > /dev/null
  for h in "${hosts[@]}"; do
    ids=(--id "$h"); [[ $h == ground_station ]] && ids+=(--id clock)
    mkdir -p "$etc/$h"
    "$bin/covernet" security export "$work/keys" "$etc/$h/security" "${ids[@]}" > /dev/null
    "$bin/covernet" security check "$etc/$h/security" "${ids[@]}" > /dev/null ||
      fail "$h: security check refused its exported bundle"
    [[ ! -e $etc/$h/security/ca/identity_ca.key ]] || fail "$h: an exported bundle holds a CA key"
  done
fi

echo "== profiles and env files, as docs/deploy.md steps 2-3 say"
for h in "${hosts[@]}"; do
  mkdir -p "$etc/$h"
  if [[ -n $secure ]]; then
    peers_profile "$h" > "$etc/$h/fastdds.xml"
    [[ $(grep -c "<address>" "$etc/$h/fastdds.xml") -eq $((3 + ${#hosts[@]})) ]] || fail "$h: peers profile wrong"
  else
    sed -e "s/192\.0\.2\.21/$(address_of "$h")/g; s/192\.0\.2\.10/$gs_address/g" \
      "$src/deploy/fastdds/covernet-lan-client.xml" > "$etc/$h/fastdds.xml"
  fi
  [[ $(grep -c "$(address_of "$h")" "$etc/$h/fastdds.xml") -ge 3 ]] || fail "$h: own address not in 3 places"
  # Clock keys: where the clock writes them (one file system stands for copying
  # each <id>.key to its machine, docs/security.md).
  sed -e "s|/etc/covernet/fastdds.xml|$etc/$h/fastdds.xml|; s|/etc/covernet/clock-keys|$var/run/clock-keys|" \
      -e "s|^#COVERNET_SECURITY_DIR=.*|${secure:+COVERNET_SECURITY_DIR=$etc/$h/security}|" \
    "$units/covernet.env.example" > "$etc/$h/covernet.env"
  [[ -z $secure ]] || grep -q "^COVERNET_SECURITY_DIR=$etc/$h/security$" "$etc/$h/covernet.env" ||
    fail "$h: env file names no security folder"
done
sed -e "s/192\.0\.2\.10/$gs_address/g" "$src/deploy/fastdds/covernet-lan-server.xml" > "$etc/discovery-server.xml"
domain=$(sed -n 's/^COVERNET_DOMAIN=//p' "$etc/ground_station/covernet.env")

on() {  # HOST CMD...: CMD on that machine, with its env file loaded the way EnvironmentFile does
  local h=$1; shift
  ip netns exec "m-$h" env $(grep -v '^#' "$etc/$h/covernet.env" | xargs) "$@"
}

echo "== sim (the reference)"
"$bin/covernet" sim "$etc/mission.yaml" --out "$work/sim" -q > /dev/null

echo "== Discovery Server, agents and ground station from the units' ExecStart (steps 3-4)"
mkdir -p "$work/logs"
pids=()
if [[ -z $secure ]]; then
  server_cmd=$(exec_start "$units/covernet-discovery-server.service" "")
  on ground_station sh -c "$server_cmd" > "$work/logs/discovery-server.log" 2>&1 &
  pids+=($!)
fi
for h in "${hosts[@]}"; do
  if [[ $h == ground_station ]]; then
    cmd=$(exec_start "$units/covernet-ground-station.service" "$h"); mkdir -p "$var/run"
  else
    cmd=$(exec_start "$units/covernet-agent@.service" "$h"); mkdir -p "$var/$h"
  fi
  on "$h" sh -c "$cmd" > "$work/logs/$h.log" 2>&1 &
  pids+=($!)
done

echo "== the clock on the ground station's machine (step 5)"
status=0
# --every-step (the same result, 916 steps instead of 257) gives the kill
# below a mission it cannot miss: skipping idle stretches, a loaded machine
# once ran from row 8 to the end between two polls.
on ground_station "$bin/covernet" run "$etc/mission.yaml" --no-spawn --every-step --out "$var/run" -q \
  ${secure:+--secure "$etc/ground_station/security"} > /dev/null 2> "$work/clock.err" &
clock=$!
ports_ok=""
for _ in $(seq 300); do  # while it runs (up to 30 s): the ports of docs/deploy.md step 1
  ports=$(ip netns exec m-sn0 ss -Hlun 2>/dev/null | awk '{print $4}' | sed 's/.*://' | sort -u | tr '\n' ' ')
  if grep -qw $((7400 + 250 * domain + 10)) <<< "$ports" && grep -qw $((7400 + 250 * domain + 11)) <<< "$ports"; then
    ports_ok=$ports; break
  fi
  sleep 0.1
done
# What Restart=on-failure does when the GN's machine loses the process: the
# same ExecStart again. Triggered by mission progress (rows of the
# ground station's mscr.csv), not wall time, so a loaded machine still kills mid-mission.
rows() { [[ -f $var/run/mscr.csv ]] && wc -l < "$var/run/mscr.csv" || echo 0; }
for _ in $(seq 1200); do [[ $(rows) -ge 8 ]] && break; kill -0 $clock 2>/dev/null || break; sleep 0.05; done
killed_at=$(rows)
pkill -KILL -f -- "--id gn0 --run-dir" || fail "gn0 was not running when the mission reached row $killed_at"
# Started again at once: systemd's RestartSec only adds wall time, the clock waits for it.
on gn0 sh -c "$(exec_start "$units/covernet-agent@.service" gn0)" > "$work/logs/gn0-restarted.log" 2>&1 &
pids+=($!)
wait $clock || status=$?
kill "${pids[@]}" 2>/dev/null || true
wait || true
if [[ $status -ne 0 ]]; then
  cat "$work/clock.err"
  for h in sn0 ground_station; do echo "--- UDP sockets on $h"; ip netns exec "m-$h" ss -Huanp; done
  for log in "$work"/logs/*.log; do echo "--- $log"; tail -n 8 "$log"; done
  fail "the clock exited $status"
fi
[[ -n $ports_ok ]] || fail "sn0 did not listen on UDP $((7400 + 250 * domain + 10))/$((7400 + 250 * domain + 11)) (domain $domain): $ports"
echo "  sn0 listens on UDP ports: $ports_ok(domain $domain)"
[[ -n $secure ]] || grep -q . "$work/logs/discovery-server.log" || fail "the Discovery Server wrote nothing"
# The clock joined with --secure, and a plain participant authenticates with no
# one: a mission that ran means every machine joined with its bundle.
[[ -z $secure ]] || echo "  every machine joined with its exported bundle, no Discovery Server"
[[ $(shm_files_left) -eq 0 ]] || fail "shared memory was used: $(ls /dev/shm)"
[[ $killed_at -lt $(wc -l < "$work/sim/mscr.csv") ]] || fail "the mission ended before gn0 was killed"
grep -q "holds [1-9][0-9]* bundles\|resum" "$work/logs/gn0-restarted.log" ||
  { tail -n 5 "$work/logs/gn0-restarted.log"; fail "the restarted gn0 did not reload its store"; }
echo "  gn0 killed at mscr.csv row $killed_at and restarted: $(grep -m1 "holds" "$work/logs/gn0-restarted.log" | sed 's/.*gn0: //')"
check_delivery "$var/run"
cmp "$work/sim/mscr.csv" "$var/run/mscr.csv" || fail "timeline differs from sim"
echo "  mscr.csv identical to sim, across 7 machines over UDP${secure:+, DDS Security on}"
echo "PASS"
