add_library(gaitopt_results STATIC
  calibrate.cpp campaign.cpp campaign_report.cpp evaluation_stream.cpp external_run.cpp optimize.cpp
  replay.cpp run_files.cpp
  sensitivity.cpp statistics.cpp sweep.cpp sweep_values.cpp)
add_library(gaitopt::results ALIAS gaitopt_results)
target_include_directories(gaitopt_results PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gaitopt>)
target_link_libraries(gaitopt_results
  PUBLIC gaitopt::optimizers nlohmann_json::nlohmann_json
  PRIVATE Boost::headers $<BUILD_INTERFACE:gaitopt_warnings>)
target_compile_definitions(gaitopt_results PRIVATE
  GAITOPT_VERSION="${PROJECT_VERSION}" GAITOPT_GIT_REVISION="${GAITOPT_GIT_REVISION}"
  GAITOPT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
install(FILES calibrate.hpp campaign.hpp campaign_report.hpp evaluation_stream.hpp external_run.hpp
  optimize.hpp replay.hpp
  run_files.hpp sensitivity.hpp statistics.hpp sweep.hpp sweep_values.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/results)
