#!/usr/bin/env bash
# The highest real-time rate at which each of the nine paper area scenarios
# keeps up: `covernet run --mode realtime --rate R` over the first WINDOW sim
# seconds of the mission (time.limit cut to WINDOW), doubling R from START
# until the p99 lag of a step behind its wall-clock schedule (summary.json
# schedule_lag) reaches one step; the last rate below that is the answer.
# Each row also shows the retransmissions per delivery at that rate. DDS
# processes, so everything runs in a private network namespace.
# Usage: tests/bench/realtime_rate.sh [BUILD_DIR] [WINDOW_S] [START_RATE] [MAX_RATE]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
window=${2:-300}
start=${3:-25}
max=${4:-3200}
if [[ "${5:-}" != --inside ]]; then
  exec "$root/tests/integration/netns_run.sh" "$0" "$build" "$window" "$start" "$max" --inside
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { grep -E "^  \"$2\": " "$1/summary.json" | head -1 | sed -E 's/.*: ([^,]*),?$/\1/'; }
lag() { grep -E "^    \"$2\": " "$1/summary.json" | head -1 | sed -E 's/.*: ([^,]*),?$/\1/'; }

printf 'window %s s of sim time per run; rate doubled from %s; load average at start: %s\n\n' \
  "$window" "$start" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '| scenario | highest rate kept up | p50 / p99 / max lag there [ms] | one step there [ms] | retransmissions / delivered there | first rate not kept up (p99 lag) |\n'
printf '|---|---:|---:|---:|---:|---:|\n'
for mode in full mobile fixed; do
  for policy in xy eddy bfs; do
    name=area-$policy-$mode
    sed -E "s/^(  limit: )[0-9.]+/\1$window/" "$root/deploy/scenarios/$name.yaml" > "$work/$name.yaml"
    grep -Eq "^  limit: $window( |$)" "$work/$name.yaml" || { echo "$name: no time.limit to cut" >&2; exit 1; }
    best="none"; best_row="| - | - | - "; failed="-"
    rate=$start
    while awk -v r="$rate" -v m="$max" 'BEGIN { exit !(r <= m) }'; do
      out=$work/$name-$rate
      "$build/bin/covernet" run "$work/$name.yaml" --out "$out" --mode realtime --rate "$rate" -q > /dev/null 2> "$out.err" \
        || { echo "$name at rate $rate failed:" >&2; cat "$out.err" >&2; exit 1; }
      if [[ "$(lag "$out" kept_up)" == true ]]; then
        best=$rate
        best_row=$(awk -v a="$(lag "$out" p50_ms)" -v b="$(lag "$out" p99_ms)" -v c="$(lag "$out" max_ms)" \
          -v s="$(lag "$out" step_wall_ms)" -v x="$(field "$out" retransmissions)" -v d="$(field "$out" delivered)" \
          'BEGIN { printf "| %.1f / %.1f / %.1f | %.1f | %s / %s ", a, b, c, s, x, d }')
      else
        failed="$rate ($(lag "$out" p99_ms) ms)"
        break
      fi
      rate=$((rate * 2))
    done
    printf '| %s | %s %s| %s |\n' "$name" "$best" "$best_row" "$failed"
  done
done
