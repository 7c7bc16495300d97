#!/usr/bin/env bash
# Installs every Debian 12 package helix needs (idempotent), then configures and
# builds the project into build/ (RelWithDebInfo, Ninja). Run as root or with sudo.
# HELIX_BUILD_DIR overrides the build folder; extra arguments go to cmake configure.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HELIX_BUILD_DIR:-$ROOT/build}"

PACKAGES=(
  build-essential cmake ninja-build pkg-config git clang-format clang-tidy
  clang libclang-rt-14-dev iproute2 iptables libnetfilter-queue-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libceres-dev libsundials-dev coinor-libipopt-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libssl-dev openssl libcpp-httplib-dev
  gnuplot-nox python3
  chromium-headless-shell fonts-dejavu-core
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}" >/dev/null
# Node.js for the test tools (tests/node: the reference MCAP readers that check every recording,
# playwright-core driving Debian's headless chromium for helix-view's browser test) and to install
# helix-view's browser-side three.js (served by helix-view itself: the page needs no internet);
# Debian's nodejs and npm when the machine has no node of its own.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  $SUDO apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
# The npm installs download while the build compiles (they need the network, not the cores).
(cd "$ROOT/tests/node" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) &
NPM_TESTS=$!
(cd "$ROOT/services/view/web" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) &
NPM_VIEW=$!

cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build "$BUILD" -j"$(nproc)"
wait "$NPM_TESTS" || { echo "setup: npm ci in tests/node failed"; exit 1; }
wait "$NPM_VIEW" || { echo "setup: npm ci in services/view/web failed"; exit 1; }
