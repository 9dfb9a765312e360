#!/usr/bin/env bash
# Usage: netns_run.sh dds_probe_test.sh CASE PROBE_WRITER PROBE_READER
#
# Multi-process DDS checks with the probe writer/reader, one CASE per ctest test:
#   delivery             two readers and a writer in separate processes; every sample
#                        arrives exactly once, in order; only 127.0.0.1 sockets, no
#                        multicast; no shared-memory files left after clean exits.
#   late_reader          the writer publishes before any reader exists; a reader
#                        started afterwards still gets everything (TRANSIENT_LOCAL).
#   killed_reader        one of two readers is SIGKILLed mid-stream: the writer keeps
#                        writing (a killed reader stays matched until its lease ends
#                        and never acknowledges; the writer must not wait for it),
#                        the other reader gets every sample in order, and the writer
#                        exits (deleting a writer whose reader never acknowledges hung
#                        in Fast DDS 2.9 about one run in two; UntypedWriter clears
#                        the history first).
#   sigkill_shm_cleanup  the writer is SIGKILLed mid-stream; the files it leaves in
#                        /dev/shm are removed (fastdds shm clean, else by hand), nothing
#                        remains, and a fresh pair works afterwards.
# Must run inside netns_run.sh: it refuses to start DDS next to a real network interface.
set -euo pipefail

if [[ $# -ne 3 ]]; then
    echo "usage: $0 delivery|late_reader|killed_reader|sigkill_shm_cleanup PROBE_WRITER PROBE_READER" >&2
    exit 2
fi
CASE=$1
WRITER=$2
READER=$3

fail() {
    echo "FAIL [$CASE]: $*" >&2
    for log in "$WORK"/*.log; do
        [[ -e "$log" ]] || continue
        echo "--- $(basename "$log")" >&2
        cat "$log" >&2
    done
    exit 1
}

# Only loopback may be visible (/proc/self/net follows our network namespace).
if awk -F: 'NR > 2 { gsub(/ /, "", $1); if ($1 != "lo") found = 1 } END { exit !found }' /proc/self/net/dev; then
    echo "refusing to start DDS: not in a private network namespace (use netns_run.sh)" >&2
    exit 2
fi

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# wait_for_line FILE PATTERN SECONDS: until a line of FILE matches PATTERN.
wait_for_line() {
    local file=$1 pattern=$2 deadline=$((SECONDS + $3))
    until grep -q -- "$pattern" "$file" 2>/dev/null; do
        ((SECONDS < deadline)) || fail "no '$pattern' in $(basename "$file") after $3 s"
        sleep 0.02
    done
}

shm_files() {
    find /dev/shm -maxdepth 1 \( -name 'fastrtps_*' -o -name 'sem.fastrtps_*' \) -printf '%f\n' | sort
}

expect_no_shm_files() {
    local left
    left=$(shm_files)
    [[ -z "$left" ]] || fail "shared-memory files left behind ($1):"$'\n'"$left"
}

# Every UDP socket of the given processes is bound to 127.0.0.1 and nobody joined the
# default discovery group 239.255.0.1 (0100FFEF in /proc/net/igmp's byte order).
expect_localhost_only() {
    local pid sockets bad
    for pid in "$@"; do
        sockets=$(ss -H -uanp | grep "pid=$pid," || true)
        [[ -n "$sockets" ]] || fail "process $pid has no UDP sockets (not the expected transports?)"
        bad=$(awk '{ print $4 }' <<<"$sockets" | grep -v '^127\.0\.0\.1:' || true)
        [[ -z "$bad" ]] || fail "process $pid has UDP sockets off 127.0.0.1: $bad"
    done
    if grep -qi '0100FFEF' /proc/net/igmp; then
        fail "a process joined multicast group 239.255.0.1"
    fi
}

# expect_exit PID STATUS NAME
expect_exit() {
    local status=0
    wait "$1" || status=$?
    [[ $status -eq $2 ]] || fail "$3 exited with $status, expected $2"
}

case "$CASE" in
delivery)
    N=5000
    "$READER" -n $N -t 30 >"$WORK/reader1.log" 2>&1 &
    r1=$!
    "$READER" -n $N -t 30 >"$WORK/reader2.log" 2>&1 &
    r2=$!
    wait_for_line "$WORK/reader1.log" '^ready' 10
    wait_for_line "$WORK/reader2.log" '^ready' 10
    # The writer holds after matching until the sockets of all three, alive,
    # are checked (it could otherwise write, be acknowledged and exit first).
    "$WRITER" -n $N -r 2 --match-timeout 20 --ack-timeout 20 --hold-file "$WORK/go" >"$WORK/writer.log" 2>&1 &
    w=$!
    wait_for_line "$WORK/writer.log" '^matched 2' 20
    expect_localhost_only $r1 $r2 $w
    touch "$WORK/go"
    expect_exit $w 0 writer
    expect_exit $r1 0 reader1
    expect_exit $r2 0 reader2
    grep -q "^received $N in order" "$WORK/reader1.log" || fail "reader1 did not confirm $N samples"
    grep -q "^received $N in order" "$WORK/reader2.log" || fail "reader2 did not confirm $N samples"
    expect_no_shm_files "after clean exits"
    ;;

late_reader)
    N=500
    "$WRITER" -n $N -r 1 --write-before-match --match-timeout 20 --ack-timeout 20 >"$WORK/writer.log" 2>&1 &
    w=$!
    wait_for_line "$WORK/writer.log" "^wrote $N" 10
    "$READER" -n $N -t 30 >"$WORK/reader.log" 2>&1 &
    r=$!
    expect_exit $r 0 reader
    expect_exit $w 0 writer
    expect_no_shm_files "after clean exits"
    ;;

killed_reader)
    # The writer's depth (qos::kStreamWriterDepth: what a reliable_stream writer
    # guarantees), slowly enough to kill one reader mid-stream.
    N=5000
    "$READER" -n 100000000 -t 60 >"$WORK/doomed.log" 2>&1 &
    doomed=$!
    "$READER" -n $N -t 60 >"$WORK/reader.log" 2>&1 &
    r=$!
    wait_for_line "$WORK/doomed.log" '^ready' 10
    wait_for_line "$WORK/reader.log" '^ready' 10
    "$WRITER" -n $N -r 2 --interval-us 100 --match-timeout 20 --no-ack-wait >"$WORK/writer.log" 2>&1 &
    w=$!
    wait_for_line "$WORK/doomed.log" '^receiving' 20
    kill -KILL $doomed
    expect_exit $doomed 137 "killed reader"
    expect_exit $w 0 writer
    expect_exit $r 0 reader
    grep -q "^received $N in order" "$WORK/reader.log" || fail "the live reader did not confirm $N samples"
    ;;

sigkill_shm_cleanup)
    "$READER" -n 100000000 -t 50 >"$WORK/reader.log" 2>&1 &
    r=$!
    wait_for_line "$WORK/reader.log" '^ready' 10
    "$WRITER" -n 100000000 --interval-us 200 >"$WORK/writer.log" 2>&1 &
    w=$!
    wait_for_line "$WORK/reader.log" '^receiving' 20
    kill -KILL $w
    expect_exit $w 137 "killed writer"
    # The reader stops on SIGTERM (exit 3) and removes its own files. Fast DDS
    # 2.9 sometimes crashes while deleting a participant whose peer was killed
    # (SIGSEGV, 139, after our code has finished); that is not what this test
    # is about, so either status is accepted.
    kill -TERM $r
    status=0; wait $r || status=$?
    [[ $status -eq 3 || $status -eq 139 ]] || fail "interrupted reader exited with $status, expected 3"
    left=$(shm_files)
    [[ -n "$left" ]] || fail "the SIGKILLed writer left no shared-memory files: this test checks nothing"
    echo "left by the killed writer:"$'\n'"$left"
    if command -v fastdds >/dev/null; then
        fastdds shm clean
    fi
    # `fastdds shm clean` only recognises ports that still have their _el lock file. If
    # the killed writer had the reader's port open, the reader's clean exit removes the
    # _el file but not the port (its user count never drops), and the tool misses it.
    # Private /dev/shm: whatever is left was made by this test's processes.
    missed=$(comm -12 <(shm_files) <(echo "$left"))
    if [[ -n "$missed" ]]; then
        echo "removing what the cleanup tool missed:"$'\n'"$missed"
        xargs -r -I{} rm -f "/dev/shm/{}" <<<"$missed"
    fi
    expect_no_shm_files "after cleanup"
    # The machine is usable again: a fresh pair talks and exits cleanly.
    "$READER" -n 200 -t 20 >"$WORK/reader-after.log" 2>&1 &
    r=$!
    "$WRITER" -n 200 >"$WORK/writer-after.log" 2>&1 &
    w=$!
    expect_exit $w 0 "writer after cleanup"
    expect_exit $r 0 "reader after cleanup"
    expect_no_shm_files "after the fresh pair"
    ;;

*)
    echo "unknown case: $CASE" >&2
    exit 2
    ;;
esac
echo "PASS [$CASE]"
