add_library(gaitopt_cli STATIC
  calibrate.cpp cli.cpp compare.cpp evaluate.cpp interrupt.cpp optimize.cpp plot.cpp replay.cpp
  python_tools.cpp report.cpp run_setup.cpp sensitivity.cpp summarize.cpp sweep.cpp transfer.cpp
  view.cpp walk_outputs.cpp)
add_library(gaitopt::cli ALIAS gaitopt_cli)
target_include_directories(gaitopt_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitopt_cli
  PUBLIC gaitopt::experiments gaitopt::mpi Boost::program_options nlohmann_json::nlohmann_json
  PRIVATE gaitopt_warnings)
target_compile_definitions(gaitopt_cli PRIVATE GAITOPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(gaitopt main.cpp)
target_link_libraries(gaitopt PRIVATE gaitopt::cli gaitopt::mpi gaitopt_warnings)
set_target_properties(gaitopt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
