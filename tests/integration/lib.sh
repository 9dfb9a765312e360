# Sourced by the integration scripts (after `set -euo pipefail`): a scratch
# folder $work removed on exit, and the checks they share.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# field RUN_DIR KEY: a top-level value of RUN_DIR/summary.json. (One sed, no
# `grep | head`: under pipefail a reader that stops early can fail the writer.)
field() { sed -nE "/^  \"$2\": /{s/.*: ([^,]*),?\$/\\1/p;q}" "$1/summary.json"; }

# wait_for SECONDS WHAT COMMAND...: polls COMMAND until it succeeds, so that a
# loaded machine only makes the wait longer; fails naming WHAT after SECONDS.
wait_for() {
  local seconds=$1 what=$2 deadline
  shift 2
  deadline=$((SECONDS + seconds))
  until "$@"; do
    ((SECONDS < deadline)) || fail "gave up after $seconds s waiting for $what"
    sleep 0.05
  done
}

# wait_while_running PID SECONDS WHAT COMMAND...: as wait_for, but gives up at
# once when process PID (the launcher) has ended, since COMMAND can then never hold.
wait_while_running() {
  local pid=$1 seconds=$2 what=$3 deadline
  shift 3
  deadline=$((SECONDS + seconds))
  until "$@"; do
    kill -0 "$pid" 2> /dev/null || fail "process $pid ended while waiting for $what"
    ((SECONDS < deadline)) || fail "gave up after $seconds s waiting for $what"
    sleep 0.05
  done
}

# count_in PATTERN FILE N: FILE exists and has at least N lines matching PATTERN.
count_in() { [[ -f $2 && $(grep -c "$1" "$2") -ge $3 ]]; }

# mscr_rows RUN_DIR: lines of RUN_DIR/mscr.csv so far (the ground station
# appends while the mission runs); at_least_rows RUN_DIR N: at least N of them.
mscr_rows() { [[ -f $1/mscr.csv ]] && wc -l < "$1/mscr.csv" || echo 0; }
at_least_rows() { [[ $(mscr_rows "$1") -ge $2 ]]; }

# no_agent_processes: no SN, GN, gateway or ground-station process is left.
no_agent_processes() { ! pgrep -f "covernet-(sn|gn|gateway|ground-station) " > /dev/null; }

# fail MESSAGE: says why, shows the end of every agent log, exits 1.
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/*/logs/*.log; do [[ -f $log ]] && { echo "--- $log"; tail -n 8 "$log"; }; done >&2
  exit 1
}

# check_delivery RUN_DIR: every generated report delivered once, MSCR 1.
check_delivery() {
  local dir=$1 gen del
  gen=$(field "$dir" generated); del=$(field "$dir" delivered)
  [[ "$gen" -gt 0 ]] || fail "$dir: nothing generated"
  [[ "$gen" == "$del" ]] || fail "$dir: generated $gen but delivered $del"
  [[ "$(field "$dir" final_mscr)" == "1.0" ]] || fail "$dir: final MSCR $(field "$dir" final_mscr), expected 1.0"
  echo "  $(basename "$dir"): generated $gen, delivered $del, duplicates dropped $(field "$dir" duplicates_dropped)"
}

# shm_files_left: how many Fast DDS shared-memory files this namespace's
# /dev/shm holds (grep -c reads all its input: no SIGPIPE for ls).
shm_files_left() { ls /dev/shm | grep -c fastrtps || true; }

# check_shm_left WHAT KILLED: no Fast DDS shared-memory file is left. When
# KILLED is 1 (a process was SIGKILLed) the count is reported, not failed: the
# launcher removes the files no live process holds, as far as it can tell
# (Fast DDS 2.9 can also hang deleting a participant whose peer was killed,
# and is then killed itself), and this namespace's private /dev/shm goes away
# with the test.
check_shm_left() {
  local left
  left=$(shm_files_left)
  if [[ $2 == 1 ]]; then
    echo "  shared-memory files left after a kill: $left"
  else
    [[ $left -eq 0 ]] || fail "$1: $left Fast DDS shared-memory files left: $(ls /dev/shm | tr '\n' ' ')"
  fi
}

# check_no_netns_left WHAT: `covernet run --netns` (or --hosts) left no network
# namespace and no interface but lo.
check_no_netns_left() {
  PATH="$PATH:/usr/sbin:/sbin"
  [[ -z "$(ip netns list)" ]] || fail "$1: namespaces left: $(ip netns list | tr '\n' ' ')"
  [[ "$(ip -o link show | grep -vc ': lo:')" -eq 0 ]] || fail "$1: interfaces left: $(ip -o link show | tr '\n' ' ')"
}
