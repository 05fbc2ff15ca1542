#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through CTest.
#
#   scripts/test.sh [--sanitizers] [--fuzz SECONDS] [ctest options...]
#
# --sanitizers  then runs the sanitizer stage, scripts/hardening.sh: the whole suite under
#               AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/, preset asan), the
#               tests labelled `parallel` under ThreadSanitizer (build-tsan/, preset tsan).
#               Also enabled by GAITOPT_SANITIZERS=1.
# --fuzz S      also runs every fuzz target of tests/fuzz for S seconds (scripts/fuzz.sh S).
# .ci/run runs scripts/test.sh, then scripts/hardening.sh --fuzz 10.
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

source scripts/stage.sh

stage setup+build scripts/setup.sh --tests
stage test ctest --test-dir build -j2 --output-on-failure "${ctest_args[@]}"
if [ "$sanitizers" = 1 ]; then
  scripts/hardening.sh ${fuzz_seconds:+--fuzz "$fuzz_seconds"} "${ctest_args[@]}"
elif [ -n "$fuzz_seconds" ]; then
  stage fuzz scripts/fuzz.sh "$fuzz_seconds"
fi
