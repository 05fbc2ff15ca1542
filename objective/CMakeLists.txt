add_library(gaitopt_objective STATIC
  budgeted_problem.cpp calibration_problem.cpp checks.cpp evaluation_fields.cpp gait_encoding.cpp gait_json.cpp
  gait2_problem.cpp gait_problem.cpp gait_settings.cpp
  objective_factory.cpp parse.cpp problem.cpp registry.cpp robust_gait2_problem.cpp robust_problem.cpp test_functions.cpp thread_pool.cpp)
add_library(gaitopt::objective ALIAS gaitopt_objective)
target_include_directories(gaitopt_objective PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gaitopt>)
target_link_libraries(gaitopt_objective PUBLIC gaitopt::sim Threads::Threads nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:gaitopt_warnings>)

# The pagmo2 bridge: a Problem as a pagmo UDP, in its own library so only its users link pagmo.
add_library(gaitopt_pagmo STATIC pagmo/udp.cpp)
add_library(gaitopt::pagmo ALIAS gaitopt_pagmo)
target_link_libraries(gaitopt_pagmo PUBLIC gaitopt::objective Pagmo::pagmo PRIVATE $<BUILD_INTERFACE:gaitopt_warnings>)
# Public headers: every .hpp of the folder.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/objective COMPONENT dev
  FILES_MATCHING PATTERN "*.hpp")
