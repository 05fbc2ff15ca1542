find_package(GTest REQUIRED)
include(GoogleTest)

# add_gaitopt_test(name source... LIBS lib...): one GoogleTest executable registered with CTest.
function(add_gaitopt_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main gaitopt_warnings)
  target_compile_definitions(${name} PRIVATE
    GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GAITOPT_BINARY="$<TARGET_FILE:gaitopt>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_gaitopt_test(encoding_test encoding_test.cpp LIBS gaitopt::objective nlohmann_json::nlohmann_json)
add_gaitopt_test(fitness_test fitness_test.cpp LIBS gaitopt::objective)
add_gaitopt_test(sim_test sim_test.cpp LIBS gaitopt::objective)
add_gaitopt_test(model_test model_test.cpp LIBS gaitopt::objective)
add_gaitopt_test(sim_accuracy_test sim_accuracy_test.cpp LIBS gaitopt::objective)
add_gaitopt_test(determinism_test determinism_test.cpp LIBS gaitopt::objective)
add_gaitopt_test(budget_test budget_test.cpp LIBS gaitopt::objective)
add_gaitopt_test(cli_test cli_test.cpp LIBS gaitopt::objective)
add_dependencies(cli_test gaitopt)

add_gaitopt_test(cmaes_test cmaes_test.cpp LIBS gaitopt::optimizers)
add_gaitopt_test(nlopt_test nlopt_test.cpp LIBS gaitopt::optimizers)
add_gaitopt_test(ssga_test ssga_test.cpp LIBS gaitopt::optimizers)
add_gaitopt_test(ceres_test ceres_test.cpp LIBS gaitopt::optimizers)
add_gaitopt_test(budget_contract_test budget_contract_test.cpp LIBS gaitopt::results)
add_gaitopt_test(gait_optimizers_test gait_optimizers_test.cpp LIBS gaitopt::optimizers)
add_gaitopt_test(statistics_test statistics_test.cpp LIBS gaitopt::results)
add_gaitopt_test(campaign_test campaign_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(campaign_test gaitopt)
add_gaitopt_test(sensitivity_test sensitivity_test.cpp LIBS gaitopt::results)
add_gaitopt_test(evaluation_stream_test evaluation_stream_test.cpp LIBS gaitopt::results)
add_dependencies(evaluation_stream_test gaitopt)
add_gaitopt_test(library_test library_test.cpp LIBS gaitopt::results)
add_gaitopt_test(newcomer_cli_test newcomer_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(newcomer_cli_test gaitopt)
add_gaitopt_test(analysis_cli_test analysis_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(analysis_cli_test gaitopt)

# The project's own code follows .clang-format.
add_test(NAME FormatFollowsClangFormat COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)

# The installed package: cmake --install into a temporary prefix, then the example consumer is
# configured, built and run against it from an empty build folder.
add_test(NAME InstalledPackageBuildsAndRunsTheConsumerExample
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_consumer -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${PROJECT_SOURCE_DIR}/tests/install_consumer_test.cmake)
set_tests_properties(InstalledPackageBuildsAndRunsTheConsumerExample PROPERTIES TIMEOUT 600)
add_gaitopt_test(beats_random_test beats_random_test.cpp LIBS gaitopt::optimizers)
add_gaitopt_test(pagmo_bridge_test pagmo_bridge_test.cpp
  LIBS gaitopt::pagmo gaitopt::optimizers nlohmann_json::nlohmann_json)
add_dependencies(pagmo_bridge_test gaitopt)
