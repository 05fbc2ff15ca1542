add_library(gaitopt_results STATIC
  calibrate.cpp campaign.cpp campaign_report.cpp evaluation_stream.cpp external_run.cpp optimize.cpp
  replay.cpp run_files.cpp
  sensitivity.cpp statistics.cpp sweep.cpp)
add_library(gaitopt::results ALIAS gaitopt_results)
target_include_directories(gaitopt_results PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitopt_results
  PUBLIC gaitopt::optimizers nlohmann_json::nlohmann_json
  PRIVATE Boost::headers gaitopt_warnings)
target_compile_definitions(gaitopt_results PRIVATE
  GAITOPT_VERSION="${PROJECT_VERSION}" GAITOPT_GIT_REVISION="${GAITOPT_GIT_REVISION}"
  GAITOPT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
