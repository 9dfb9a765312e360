#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in BUILD_DIR and runs
# each on its corpus in tests/fuzz/corpus/<target>/ for SECONDS seconds (or,
# with RUNS set, for that many inputs). Exits non-zero on the first finding
# (crash, sanitizer report, leak, timeout); the reproducer lands in BUILD_DIR.
# Usage: run_fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]     (RUNS=N overrides;
#        TARGETS="scenario envelope" runs only those, default all four)
set -euo pipefail
build=$1; seconds=${2:-15}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
command -v clang++ > /dev/null || { echo "run_fuzz: clang++ not found (deploy/install-deps.sh installs it)" >&2; exit 1; }
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CXX=clang++ cmake -S "$here" -B "$build" "${launcher[@]}" > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" -j "${JOBS:-2}" > "$build.build.log" 2>&1 || { tail -n 40 "$build.build.log" >&2; exit 1; }
for target in ${TARGETS:-scenario points_csv event_log envelope}; do
  corpus="$here/corpus/$target"
  # New inputs go to a scratch folder: the committed corpus stays small.
  scratch=$(mktemp -d)
  limit=(-max_total_time="$seconds")
  [[ -n ${RUNS:-} ]] && limit=(-runs="$RUNS")
  echo "== fuzz_$target"
  log="$build/fuzz_$target.log"
  status=0
  (cd "$build" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "./fuzz_$target" "${limit[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    "$scratch" "$corpus") > "$log" 2>&1 || status=$?
  rm -rf "$scratch"
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed 's/^/  /' || true
  if [[ $status -ne 0 ]]; then
    grep -E -A30 "ERROR|deadly signal|uncaught|Test unit written" "$log" | head -60 >&2 || tail -n 40 "$log" >&2
    echo "FAIL: fuzz_$target (exit $status); log: $log" >&2
    exit 1
  fi
done
echo "PASS"
