#!/usr/bin/env bash
# Installs what is missing (Debian packages only), then configures and builds gaitopt in build/.
#
#   scripts/setup.sh           the CLI, the Python module and their shipped files (the main job)
#   scripts/setup.sh --tests   also the test suite, the benchmarks and what they need (test.sh)
#
# dpkg-dev gives dpkg-shlibdeps, which `cpack -G DEB` uses for the package's dependencies.
# libjs-three is inlined into the walk viewer pages and libjs-chart.js (Chart.js 3) into the
# report pages; ffmpeg and chromium render the videos and run the browser tests (which are
# skipped, with the reason, where Chromium cannot start).
# Idempotent: packages already installed are left alone; a second run only rebuilds.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=main
case "${1:-}" in
  --tests) mode=tests ;;
  "") ;;
  *) echo "setup: unknown option '$1': expected nothing (the CLI and the Python module) or --tests" >&2; exit 2 ;;
esac

# What the CLI, the Python module and the main job (compare, plot) need.
packages=(
  g++ make cmake pkg-config git python3 python3-matplotlib python3-numpy
  libode-dev libeigen3-dev libnlopt-cxx-dev libceres-dev libboost-program-options-dev
  nlohmann-json3-dev zlib1g-dev libopenmpi-dev openmpi-bin libpagmo-dev
  python3-dev pybind11-dev python3-pybind11 libjs-three libjs-chart.js
)
# What the test command adds: the test frameworks, the sanitizer and fuzz compiler, the browser
# and video tools, the documentation site, the packaging tools and their checker.
if [ "$mode" = tests ]; then
  packages+=(
    clang-format libgtest-dev libbenchmark-dev python3-scipy python3-deap python3-pytest
    clang libclang-rt-14-dev ffmpeg chromium
    doxygen python3-sphinx python3-myst-parser python3-breathe furo libjs-sphinxdoc
    dpkg-dev lintian man-db
  )
fi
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

if [ "$mode" = tests ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGAITOPT_BUILD_TESTS=ON -DGAITOPT_BUILD_BENCHMARKS=ON >/dev/null
  cmake --build build -j2
else
  # A build folder configured before keeps its choices; a new one builds no test or benchmark.
  if [ -f build/CMakeCache.txt ]; then
    cmake -S . -B build >/dev/null
  else
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGAITOPT_BUILD_TESTS=OFF -DGAITOPT_BUILD_BENCHMARKS=OFF >/dev/null
  fi
  cmake --build build -j2 --target gaitopt gaitopt_python
fi
