#!/usr/bin/env bash
# Installs the Debian packages c3d needs (idempotent: apt is skipped when all are
# present) and builds Release into build/, executables in build/bin/.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake g++ make pkg-config
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libtbb-dev libeigen3-dev
  libsqlite3-dev libssl-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev ccache
  libosmesa6-dev libfreetype-dev fonts-dejavu-core     # sim: offscreen renderer and its font
  libopencv-dev libapriltag-dev                        # ar_runtime: camera, calibration, tags
  chromium xvfb xdotool                                # grader's report test, AR window tests (xdotool types keys)
  libboost1.81-dev openssl                             # classroom: Boost.Beast (HTTP, WebSocket); its TLS test makes a certificate
)
# The browser client is built with Node.js and npm; a machine that has them
# (from any source) keeps its own, else Debian's are installed.
command -v npm >/dev/null 2>&1 || PACKAGES+=(nodejs npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The classroom's browser client: npm packages pinned by package-lock.json.
if [[ -f classroom/web/package-lock.json ]]; then
  (cd classroom/web && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error && npm run --silent build)
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
