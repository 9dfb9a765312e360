#!/usr/bin/env bash
# Installs the Debian packages covernet needs; does nothing when all are present.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libsqlite3-dev libcpp-httplib-dev
  libssl-dev openssl
  cyclonedds-dev cyclonedds-tools
  iproute2 util-linux nftables systemd
  chromium chromium-driver
  # clang and its libFuzzer/sanitizer runtimes: the fuzz targets in tests/fuzz
  clang libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# The browser test needs npm; the machine's own Node.js usually brings it.
command -v npm >/dev/null || missing+=(nodejs npm)

# The dashboard's browser test drives Debian's chromium with playwright-core
# (never a downloaded browser), installed from the committed lock file.
e2e_modules() {
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/tests/e2e"
  if cmp -s "$dir/package-lock.json" "$dir/node_modules/.covernet-lock.json"; then return 0; fi
  echo "install-deps: npm ci in tests/e2e"
  (cd "$dir" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
  cp "$dir/package-lock.json" "$dir/node_modules/.covernet-lock.json"
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  e2e_modules
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
e2e_modules
