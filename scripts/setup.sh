#!/usr/bin/env bash
# Installs what is missing (Debian packages only), then configures and builds gaitopt in build/.
# dpkg-dev gives dpkg-shlibdeps, which `cpack -G DEB` uses for the package's dependencies.
# libjs-three is inlined into the walk viewer pages and libjs-chart.js (Chart.js 3) into the
# report pages; ffmpeg and chromium render the videos and run the browser tests (which are
# skipped, with the reason, where Chromium cannot start).
# Idempotent: packages already installed are left alone; a second run only rebuilds.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ make cmake pkg-config git clang-format python3 python3-matplotlib python3-numpy dpkg-dev
  libode-dev libeigen3-dev libnlopt-cxx-dev libceres-dev libboost-program-options-dev
  nlohmann-json3-dev zlib1g-dev libgtest-dev libbenchmark-dev libopenmpi-dev openmpi-bin libpagmo-dev
  python3-dev pybind11-dev python3-pybind11 python3-scipy python3-deap python3-pytest
  clang libclang-rt-14-dev
  libjs-three libjs-chart.js ffmpeg chromium
  doxygen python3-sphinx python3-myst-parser python3-breathe furo
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
