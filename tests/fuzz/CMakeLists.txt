# libFuzzer targets (GAITOPT_BUILD_FUZZERS=ON, clang++; CMake preset fuzz). scripts/fuzz.sh runs
# each with its seed corpus in corpus/<target>/.
set(GAITOPT_FUZZERS
  genome_json_fuzzer stdin_lines_fuzzer config_fuzzer set_values_fuzzer optimizer_options_fuzzer
  sweep_values_fuzzer manifest_fuzzer run_json_fuzzer trace_csv_fuzzer best_json_fuzzer)
foreach(fuzzer ${GAITOPT_FUZZERS})
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_libraries(${fuzzer} PRIVATE gaitopt::cli gaitopt_warnings)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
# The list scripts/fuzz.sh runs.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt "${GAITOPT_FUZZERS}")
