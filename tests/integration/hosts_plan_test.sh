#!/usr/bin/env bash
# Usage: hosts_plan_test.sh BIN_DIR SCENARIO HOST_PLAN [LARGE_SCENARIO]
# Must run inside netns_run.sh as root. The multi-host drill of docs/deploy.md
# "Host plans": `covernet run --netns --hosts HOST_PLAN` places the mission's
# processes on the plan's hosts, one network namespace per host ("machine"):
#   - bad plans (an unknown agent, one placed twice, one placed nowhere, a host
#     over the one-host participant limit: all of LARGE_SCENARIO's agents, by
#     default SCENARIO's, on one) are refused with exit 2 naming it;
#   - while the mission runs there is exactly one namespace per planned host,
#     every agent process runs in its host's namespace, the clock in the plan's
#     clock host, and discovery goes through the Discovery Server;
#   - the run writes sim's mscr.csv byte for byte and delivers every report
#     exactly once (no duplicates);
#   - nothing is left behind: no process, no namespace, no shared-memory file.
# HOST_PLAN lists each host's agents as `agents: [...]` of ids and ranges (the
# test reads the placement itself, not from the launcher).
set -euo pipefail
bin=$1; scenario=$2; plan=$3; large=${4:-$2}
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
PATH="$PATH:/usr/sbin:/sbin"

check_clean() {
  check_no_netns_left "$1"
  check_shm_left "$1" 0
  ! pgrep -f "covernet-(sn|gn|gateway|ground-station) |fast-discovery-server" > /dev/null ||
    fail "$1: processes left: $(pgrep -af 'covernet-|fast-discovery-server')"
}

refused() {  # WHAT PLAN_TEXT MESSAGE: the plan is refused with exit 2 and MESSAGE, nothing started
  local status=0
  printf '%s\n' "$2" > "$work/bad.yaml"
  "$bin/covernet" run "$scenario" --netns --hosts "$work/bad.yaml" --out "$work/bad" -q 2> "$work/bad.err" ||
    status=$?
  [[ $status -eq 2 ]] || { cat "$work/bad.err"; fail "$1: exit $status, expected 2"; }
  grep -qF -- "$3" "$work/bad.err" || { cat "$work/bad.err"; fail "$1: no message '$3'"; }
  echo "  $1: $(head -n 1 "$work/bad.err")"
  check_clean "$1"
}

echo "== bad plans are refused"
refused "unknown agent" "hosts: [{name: m0, agents: [sn9999]}]" "host m0: agent 'sn9999' is not in the scenario"
refused "placed twice" "hosts: [{name: m0, roles: [sn, gn, gateway, ground_station]}, {name: m1, agents: [sn0]}]" \
  "agent sn0 is placed twice: on host m0 and on host m1"
refused "placed nowhere" "hosts: [{name: m0, roles: [sn, gn, gateway]}]" "1 agent is placed on no host: ground_station"
# Every agent of a mission too large for one host (SCENARIO, or LARGE_SCENARIO) on one host.
saved=$scenario; scenario=$large
refused "one host too many" "hosts: [{name: big, roles: [sn, gn, gateway, ground_station]}]" "host big runs "
scenario=$saved

# The plan's placement, read independently of the launcher: each host's
# `- name:` line, then its `agents: [...]` of ids and ranges like sn0-sn63.
declare -A host_of
host=""
while IFS= read -r line; do
  [[ $line =~ name:\ *([A-Za-z0-9_]+) ]] && host=${BASH_REMATCH[1]}
  [[ $line =~ agents:\ *\[(.*)\] ]] || continue
  for e in ${BASH_REMATCH[1]//,/ }; do
    if [[ $e =~ ^([a-z_]+)([0-9]+)-[a-z_]+([0-9]+)$ ]]; then
      for n in $(seq "${BASH_REMATCH[2]}" "${BASH_REMATCH[3]}"); do host_of[${BASH_REMATCH[1]}$n]=$host; done
    else
      host_of[$e]=$host
    fi
  done
done < "$plan"

echo "== sim (the reference)"
"$bin/covernet" sim "$scenario" --out "$work/sim" -q > /dev/null

echo "== covernet run --netns --hosts $(basename "$plan")"
hosts=$(sed -nE 's/^ *- *name: *([A-Za-z0-9_]+).*/\1/p' "$plan")
clock_host=$(sed -nE 's/^clock: *([A-Za-z0-9_]+).*/\1/p' "$plan")
[[ -n $clock_host ]] || clock_host=$(head -n 1 <<< "$hosts")  # the ground station's host, first in our plans
"$bin/covernet" run "$scenario" --netns --hosts "$plan" --out "$work/run" > "$work/run.out" 2> "$work/run.err" &
launcher=$!
trap 'kill $launcher 2> /dev/null || true; rm -rf "$work"' EXIT  # a failed check stops the mission too
# Every agent process is up (none exits before the clock's stop, which comes
# only after all of them were ready): check where each runs right then, since
# a short mission on a fast machine may be over a few seconds later.
all_agents_up() {
  [[ $(pgrep -fc "covernet-(sn|gn|gateway|ground-station) " || true) -ge ${#host_of[@]} ]] && return 0
  kill -0 $launcher 2> /dev/null && return 1
  cat "$work/run.err"
  fail "the run ended before all its agent processes were up"
}
wait_for 900 "every agent process of the plan" all_agents_up
namespaces=$(ip netns list | sed -nE "s/^covernet-$launcher-([A-Za-z0-9_]+).*/\1/p" | grep -vx switch | sort | tr '\n' ' ')
[[ $namespaces == "$(sort <<< "$hosts" | tr '\n' ' ')" ]] ||
  fail "namespaces '$namespaces', the plan's hosts are '$(tr '\n' ' ' <<< "$hosts")'"
# Which namespace each process is in, read at once from /proc (inode numbers)
# so that the check is over long before the mission is.
declare -A host_of_inode
for h in $hosts; do host_of_inode[$(stat -L -c %i "/run/netns/covernet-$launcher-$h")]=$h; done
inode_of() { readlink "/proc/$1/ns/net" | tr -dc 0-9; }
# A process may finish its part and exit while this runs (the run's own
# result below says whether any failed): it is counted as gone, not placed.
placed=0; gone=0
declare -A on_host
for pid in $(pgrep -f "covernet-(sn|gn|gateway|ground-station) "); do
  id=$(tr '\0' '\n' < "/proc/$pid/cmdline" 2> /dev/null | sed -n '/^--id$/{n;p;q}' || true)
  inode=$(inode_of "$pid" 2> /dev/null || true)
  if [[ -z $id || -z $inode ]]; then gone=$((gone + 1)); continue; fi
  [[ -n ${host_of[$id]:-} ]] || fail "agent process $id ($pid) is not in the plan"
  [[ ${host_of_inode[$inode]:-} == "${host_of[$id]}" ]] ||
    fail "$id runs in namespace ${host_of_inode[$inode]:-"(not a host of the plan)"}, its plan host is ${host_of[$id]}"
  placed=$((placed + 1)); on_host[${host_of[$id]}]=1
done
[[ $((placed + gone)) -eq ${#host_of[@]} ]] || fail "$placed agent processes running ($gone gone), the plan places ${#host_of[@]}"
for h in $hosts; do [[ -n ${on_host[$h]:-} ]] || fail "no agent process found in host $h"; done
# The launcher's thread entered the clock's host before creating the clock's participant.
[[ ${host_of_inode[$(inode_of $launcher)]:-} == "$clock_host" ]] ||
  fail "the clock does not run in the plan's clock host $clock_host"
echo "  one namespace per host ($namespaces), $placed agent processes each in its host's namespace ($gone exited before the check)"
status=0; wait $launcher || status=$?
[[ $status -eq 0 ]] || { cat "$work/run.err"; fail "the run exited $status"; }
grep -q . "$work/run/logs/discovery-server.log" || fail "no Discovery Server log"
grep -q "<discoveryProtocol>CLIENT" "$work/run/netns/$clock_host.xml" || fail "$clock_host's profile is not a Discovery Server client's"
for h in $hosts; do [[ -s "$work/run/netns/$h.xml" ]] || fail "no profile for host $h"; done
check_delivery "$work/run"
[[ "$(field "$work/run" duplicates_dropped)" == 0 ]] || fail "duplicates dropped: $(field "$work/run" duplicates_dropped)"
cmp "$work/sim/mscr.csv" "$work/run/mscr.csv" || fail "run and sim timelines differ"
echo "  mscr.csv identical to sim ($(wc -l < "$work/run/mscr.csv") lines)"
grep "agents ready" "$work/run.err" || fail "no start-up line"
echo "  wall $(field "$work/run" wall_s) s"
for log in "$work"/run/logs/*.log; do
  [[ $(basename "$log") == discovery-server.log ]] && continue  # not one of ours
  grep -q "stopped after" "$log" || fail "$log: process did not stop cleanly"
done
check_clean "after the run"
echo "PASS"
