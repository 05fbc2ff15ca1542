#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through CTest.
#
#   scripts/test.sh [--sanitizers] [--fuzz SECONDS] [ctest options...]
#
# --sanitizers  also builds with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/,
#               CMake preset asan) and runs the whole suite under it, then with ThreadSanitizer
#               (build-tsan/, preset tsan) and runs the tests labelled `parallel`. Any report
#               fails the run (halt_on_error); suppressions: tests/sanitizers/*.supp.
#               Also enabled by GAITOPT_SANITIZERS=1.
# --fuzz S      also runs every fuzz target of tests/fuzz for S seconds (scripts/fuzz.sh S).
# Each stage prints its wall time ("stage NAME: N s").
set -euo pipefail
cd "$(dirname "$0")/.."

sanitizers="${GAITOPT_SANITIZERS:-0}"
fuzz_seconds=""
ctest_args=()
while (($#)); do
  case "$1" in
    --sanitizers) sanitizers=1 ;;
    --fuzz) fuzz_seconds="${2:?--fuzz needs SECONDS}"; shift ;;
    --fuzz=*) fuzz_seconds="${1#--fuzz=}" ;;
    *) ctest_args+=("$1") ;;
  esac
  shift
done

stage() {  # stage NAME command...: runs the command and prints its wall time
  local name="$1" start=$SECONDS
  shift
  echo "==> stage $name" >&2
  "$@"
  echo "stage $name: $((SECONDS - start)) s" >&2
}

stage setup+build scripts/setup.sh
stage test ctest --test-dir build -j2 --output-on-failure "${ctest_args[@]}"
if [ "$sanitizers" = 1 ]; then
  stage asan-configure cmake --preset asan
  stage asan-build cmake --build --preset asan
  stage asan-test ctest --preset asan "${ctest_args[@]}"
  stage tsan-configure cmake --preset tsan
  stage tsan-build cmake --build --preset tsan
  stage tsan-test ctest --preset tsan "${ctest_args[@]}"
fi
if [ -n "$fuzz_seconds" ]; then
  stage fuzz scripts/fuzz.sh "$fuzz_seconds"
fi
