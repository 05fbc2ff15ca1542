add_library(gaitopt_results STATIC
  calibrate.cpp calibration_input.cpp campaign.cpp campaign_grid.cpp evaluation_stream.cpp external_run.cpp
  folder_identity.cpp hypervolume.cpp ioh_export.cpp manifest.cpp optimize.cpp ranked_table.cpp record_json.cpp
  replay.cpp run_files.cpp run_folder.cpp transfer.cpp
  sensitivity.cpp statistics.cpp summary_statistics.cpp sweep.cpp sweep_values.cpp walk_page.cpp
  report_page.cpp)
add_library(gaitopt::results ALIAS gaitopt_results)
target_include_directories(gaitopt_results PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gaitopt>)
target_link_libraries(gaitopt_results
  PUBLIC gaitopt::optimizers nlohmann_json::nlohmann_json
  PRIVATE Boost::headers $<BUILD_INTERFACE:gaitopt_warnings>)
target_compile_definitions(gaitopt_results PRIVATE
  GAITOPT_VERSION="${PROJECT_VERSION}" GAITOPT_GIT_REVISION="${GAITOPT_GIT_REVISION}"
  GAITOPT_BUILD_TYPE="${CMAKE_BUILD_TYPE}" GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GAITOPT_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
install(FILES calibrate.hpp calibration_input.hpp campaign.hpp campaign_report.hpp
  evaluation_stream.hpp external_run.hpp folder_identity.hpp hypervolume.hpp ioh_export.hpp manifest.hpp
  record_json.hpp
  optimize.hpp ranked_table.hpp replay.hpp run_files.hpp run_folder.hpp sensitivity.hpp
  statistics.hpp summary_statistics.hpp sweep.hpp sweep_values.hpp transfer.hpp walk_page.hpp
  report_page.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/results)
