#!/usr/bin/env bash
# Refactor check: two `covernet` binaries must leave byte-identical result files
# on every shipped scenario and map. `sim` on each deploy/scenarios/*.yaml that is
# a mission (mscr.csv, summary.json, coverage.json, scatter_run.csv, ...), `coverage
# --json` on the camera scenarios, `plan-ropes` (both methods) on deploy/maps/*.csv,
# and `plan-scatter` (small, fixed seed). summary.json's wall_s is the one field
# allowed to differ (wall-clock time); everything else is compared with cmp.
#
# Usage: compare_outputs.sh <reference covernet> <candidate covernet> <work dir>
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: $0 <reference covernet> <candidate covernet> <work dir>" >&2
  exit 2
fi
reference=$1
candidate=$2
work=$3
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# Runs every output-producing command with binary $1 into folder $2.
produce() {
  local bin=$1 out=$2 scenario name map
  mkdir -p "$out"
  for scenario in "$source_dir"/deploy/scenarios/*.yaml; do
    name=$(basename "$scenario" .yaml)
    if grep -q '^kind: camera_coverage' "$scenario"; then
      "$bin" coverage --json "$scenario" > "$out/$name.coverage.json"
    else
      "$bin" sim --quiet "$scenario" --out "$out/$name" > "$out/$name.stdout"
    fi
  done
  for map in "$source_dir"/deploy/maps/*.csv; do
    name=$(basename "$map" .csv)
    "$bin" plan-ropes "$map" --method proposed --threads 1 --out "$out/$name-proposed.plan.json" > /dev/null
    "$bin" plan-ropes "$map" --method kmeans --threads 1 --out "$out/$name-kmeans.plan.json" > /dev/null
  done
  "$bin" plan-scatter --trials 3 --seed 7 --threads 1 --out "$out/scatter" > /dev/null
}

# Drops the wall-clock figures and names the run folder alike, the only things
# that differ between two runs of one binary into two folders.
without_wall_time() {
  grep -v -E '"wall_s"|"replan_[a-z0-9_]+"|^wall ' "$1" | sed -E -e "s#$work/(reference|candidate)#RUN#g" \
    -e 's/wall [0-9.]+ s/wall X s/' || true
}

produce "$reference" "$work/reference"
produce "$candidate" "$work/candidate"

status=0
compared=0
while IFS= read -r -d '' file; do
  relative=${file#"$work/reference/"}
  other="$work/candidate/$relative"
  compared=$((compared + 1))
  if [[ ! -f $other ]]; then
    echo "missing in candidate: $relative"
    status=1
  elif [[ $relative == */summary.json || $relative == *.stdout ]]; then
    if ! cmp -s <(without_wall_time "$file") <(without_wall_time "$other"); then
      echo "differs (beyond wall time): $relative"
      status=1
    fi
  elif ! cmp -s "$file" "$other"; then
    echo "differs: $relative"
    status=1
  fi
done < <(find "$work/reference" -type f \( -name '*.csv' -o -name '*.json' -o -name '*.svg' -o -name '*.stdout' \) -print0 | sort -z)

if [[ $status -eq 0 ]]; then
  echo "all $compared result files identical"
fi
exit $status
