#!/usr/bin/env bash
# The sanitizer stage: builds and runs the suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (CMake preset asan, build-asan/, every test but the two that rebuild or rerun the Release tree),
# then the tests labelled `parallel` under ThreadSanitizer (preset tsan, build-tsan/), then, with
# --fuzz SECONDS, every fuzz target for SECONDS (scripts/fuzz.sh). Any sanitizer report fails the
# run (halt_on_error); suppressions: tests/sanitizers/*.supp. Expects scripts/setup.sh to have
# installed the packages (scripts/test.sh runs it first). Each stage prints its wall time. Both
# sanitizer builds keep line tables only (-g1): reports name files and lines, and the builds are
# faster than with full debug information.
#
#   scripts/hardening.sh [--fuzz SECONDS] [ctest options...]
set -euo pipefail
cd "$(dirname "$0")/.."

fuzz_seconds=""
ctest_args=()
while (($#)); do
  case "$1" in
    --fuzz) fuzz_seconds="${2:?--fuzz needs SECONDS}"; shift ;;
    --fuzz=*) fuzz_seconds="${1#--fuzz=}" ;;
    *) ctest_args+=("$1") ;;
  esac
  shift
done

source scripts/stage.sh

stage asan-configure cmake --preset asan
stage asan-build cmake --build --preset asan
stage asan-test ctest --preset asan "${ctest_args[@]}"
stage tsan-configure cmake --preset tsan
# TSan runs only the tests labelled `parallel`: build their executables and the CLI they call.
stage tsan-build cmake --build --preset tsan --target parallel_tests
stage tsan-test ctest --preset tsan "${ctest_args[@]}"
if [ -n "$fuzz_seconds" ]; then
  stage fuzz scripts/fuzz.sh "$fuzz_seconds"
fi
