# libFuzzer targets (GAITOPT_BUILD_FUZZERS=ON, clang++; CMake preset fuzz). scripts/fuzz.sh runs
# each with its seed corpus in corpus/<target>/. Without libFuzzer, the corpus replay below.
set(GAITOPT_FUZZERS
  genome_json_fuzzer stdin_lines_fuzzer config_fuzzer set_values_fuzzer optimizer_options_fuzzer
  sweep_values_fuzzer manifest_fuzzer run_json_fuzzer trace_csv_fuzzer best_json_fuzzer)
if(GAITOPT_BUILD_FUZZERS)
  foreach(fuzzer ${GAITOPT_FUZZERS})
    add_executable(${fuzzer} ${fuzzer}.cpp)
    target_link_libraries(${fuzzer} PRIVATE gaitopt::cli gaitopt_warnings)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  endforeach()
  # The list scripts/fuzz.sh runs.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt "${GAITOPT_FUZZERS}")
else()
  # The ordinary build (GAITOPT_FUZZ_REPLAY): every target in one program, fuzz_corpus_replay
  # (corpus_replay_main.cpp), each with its entry point renamed, and one test per target that
  # replays its seed corpus: the targets compile with every change, and their corpora are
  # regression tests.
  set(entries "")
  foreach(fuzzer ${GAITOPT_FUZZERS})
    set_source_files_properties(${fuzzer}.cpp PROPERTIES
      COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=gaitopt_fuzz_${fuzzer})
    string(APPEND entries "GAITOPT_FUZZ_TARGET(${fuzzer})\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.inc "${entries}")
  list(TRANSFORM GAITOPT_FUZZERS APPEND .cpp OUTPUT_VARIABLE fuzzer_sources)
  add_executable(fuzz_corpus_replay corpus_replay_main.cpp ${fuzzer_sources})
  target_include_directories(fuzz_corpus_replay PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(fuzz_corpus_replay PRIVATE gaitopt::cli gaitopt_warnings)
  foreach(fuzzer ${GAITOPT_FUZZERS})
    add_test(NAME FuzzCorpusReplays.${fuzzer}
      COMMAND fuzz_corpus_replay ${fuzzer} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${fuzzer})
  endforeach()
endif()
