#!/usr/bin/env bash
# benderlab set-up on a Debian 12 machine: installs the Debian packages that are missing,
# configures and builds (Release), then does one of:
#   ./setup.sh run    the main job: the default virtual bender-element test (benderlab run)
#   ./setup.sh test   the test suite (ctest)
#   ./setup.sh build  build only
# BUILD_DIR (default: build) and JOBS (default: nproc) may be set in the environment.
set -euo pipefail
cd "$(dirname "$0")"

mode=${1:-build}
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libfftw3-dev libhdf5-dev libgsl-dev
  catch2 libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libplplot-dev plplot-driver-cairo
  libbenchmark-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBENDERLAB_WERROR=ON >&2
cmake --build "$build_dir" -j "$jobs" >&2

case "$mode" in
  run)   "$build_dir/cli/benderlab" run ;;
  test)  ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" ;;
  build) ;;
  *) echo "setup: unknown mode '$mode' (expected run, test or build)" >&2; exit 2 ;;
esac
