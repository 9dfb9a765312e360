# Sourced by the integration scripts (after `set -euo pipefail`): a scratch
# folder $work removed on exit, and the checks they share.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# field RUN_DIR KEY: a top-level value of RUN_DIR/summary.json.
field() { grep -E "^  \"$2\": " "$1/summary.json" | head -1 | sed -E 's/.*: ([^,]*),?$/\1/'; }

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
