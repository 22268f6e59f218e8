#!/usr/bin/env bash
# Installs irlbench's Debian 12 packages that are missing. Idempotent; runs apt-get only when
# something is missing. Sourced or run by scripts/build.sh.
set -euo pipefail

IRL_PACKAGES=(
  build-essential cmake pkg-config ccache lld git python3   # lld: faster links (CMakeLists.txt)
  libmujoco-dev libqhull-dev          # MuJoCo 2.2.2 (its CMake config needs qhull's headers)
  libosmesa6-dev                      # off-screen software GL
  libeigen3-dev liburdfdom-dev
  libopencv-dev libopencv-contrib-dev # imgcodecs for PNG frames; aruco for the agent
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev
  libtorch-dev                        # the learning target of later issues
  time                                # /usr/bin/time -v for the benchmark's peak memory
  clang libclang-rt-14-dev            # libFuzzer + ASan/UBSan runtimes for the sanitizer build and scripts/fuzz.sh (tests/fuzz/)
  python3-jsonschema                  # validates result.json against reports/schema/ (tests)
  chromium                            # the headless browser test of report.html
  parallel libxml2-utils              # scripts/suite_parallel.sh (GNU parallel); xmllint checks junit.xml (tests)
)

missing=()
for p in "${IRL_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# ccache (CMake uses it when installed): paths under the checkout are hashed relative to it and
# the build directory is not hashed, so a fresh checkout elsewhere (CI) reuses the objects an
# earlier build of the same sources left in the cache. Debug info then names paths relative to
# the checkout.
export CCACHE_BASEDIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export CCACHE_NOHASHDIR=1
