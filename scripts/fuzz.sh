#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset fuzz: clang++, ASan + UBSan, build-fuzz/) and runs
# each for SECONDS (default 20) from its seed corpus tests/fuzz/corpus/<target>/, one after the
# other, one worker each. New inputs go to build-fuzz/corpus/<target>/ (not the repository);
# crashes to build-fuzz/crashes/<target>/. Exit status non-zero when any target finds a crash.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
shift || true
if [ "${GAITOPT_FUZZ_SKIP_BUILD:-0}" != 1 ]; then  # set when another fuzz.sh just built
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
fi
targets=("$@")
if ((${#targets[@]} == 0)); then read -r -a targets <<<"$(tr ';' ' ' <build-fuzz/tests/fuzz/fuzzers.txt)"; fi
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=()
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t"
  log="build-fuzz/$t.log"
  echo "fuzz $t: ${seconds} s" >&2
  if build-fuzz/tests/fuzz/"$t" -max_total_time="$seconds" -max_len=4096 \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="build-fuzz/crashes/$t/" \
      "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz $t: ok, ${execs:-?} executions" >&2
  else
    echo "fuzz $t: FAILED (see $log; inputs in build-fuzz/crashes/$t/)" >&2
    tail -40 "$log" >&2
    failed+=("$t")
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: crashes in ${failed[*]}" >&2
  exit 1
fi
