#!/usr/bin/env bash
# Usage: netns_run.sh CMD [ARGS...]
#
# Runs CMD in private namespaces so DDS tests can never reach the real network or
# another test's shared memory:
#   - network: only a loopback interface (default Fast DDS discovery multicasts to
#     every interface, including the one that leaves the machine);
#   - mount: a fresh tmpfs on /dev/shm (Fast DDS shared-memory segments of killed
#     processes stay behind and pile up in the shared /dev/shm) and on /run/netns
#     (a namespace a test names there must not outlive it on the machine, or
#     clash with another run's);
#   - pid: when CMD ends (or this script is killed) every process it started dies too.
# Not root: a user namespace maps us to root inside, which is enough for all of this.
# Exits with CMD's status.
set -euo pipefail

if [[ $# -lt 1 ]]; then
    echo "usage: $0 CMD [ARGS...]" >&2
    exit 2
fi

if [[ "$1" != "--inside-namespace" ]]; then
    flags=(--net --mount --propagation private --pid --fork --mount-proc --kill-child)
    if [[ "$(id -u)" -ne 0 ]]; then
        flags+=(--user --map-root-user)
    fi
    exec unshare "${flags[@]}" -- "$0" --inside-namespace "$@"
fi
shift

# Now PID 1 of a fresh PID namespace, in a fresh network and mount namespace.
PATH="$PATH:/usr/sbin:/sbin"

cleanup() {
    local status=$?
    trap - EXIT INT TERM
    # Stop whatever CMD left running, politely first so participants remove their own
    # segments, then for good.
    local pids
    pids="$(pgrep -P $$ || true)"
    if [[ -n "$pids" ]]; then
        kill -TERM $pids 2>/dev/null || true
        # Up to 5 s to exit (kill -0 succeeds while any of them is alive), not a fixed nap.
        for _ in $(seq 100); do kill -0 $pids 2>/dev/null || break; sleep 0.05; done
        kill -KILL $pids 2>/dev/null || true
    fi
    rm -f /dev/shm/fastrtps_* /dev/shm/sem.fastrtps_* 2>/dev/null || true
    umount /dev/shm 2>/dev/null || true
    exit "$status"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

ip link set lo up
mount -t tmpfs -o mode=1777,size=256m covernet-test-shm /dev/shm
mkdir -p /run/netns
mount -t tmpfs -o mode=755,size=1m covernet-test-netns /run/netns

"$@"
