#!/usr/bin/env bash
# Usage: dashboard_e2e_test.sh BIN_DIR SCENARIO OUT_DIR [--netns]
# Must run inside netns_run.sh (DDS processes; chromium talks to loopback only).
# playwright-core comes from tests/e2e/node_modules (deploy/install-deps.sh runs
# `npm ci` there); the browser is Debian's /usr/bin/chromium, never a download.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1; scenario=$2; out=$3; netns=${4:-}
[[ -d $here/node_modules/playwright-core ]] || {
  echo "FAIL: $here/node_modules/playwright-core missing: run deploy/install-deps.sh (npm ci in tests/e2e)" >&2
  exit 1
}
[[ -x /usr/bin/chromium ]] || { echo "FAIL: /usr/bin/chromium missing: run deploy/install-deps.sh" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 HOME="$out/home"
mkdir -p "$HOME"
status=0
node "$here/dashboard.e2e.js" "$bin" "$scenario" "$out" $netns || status=$?
if [[ $status -ne 0 ]]; then
  for log in "$out"/run/logs/*.log; do [[ -f $log ]] && { echo "--- $log"; tail -n 8 "$log"; }; done >&2
fi
echo "screenshots: $out/*.png"
exit $status
