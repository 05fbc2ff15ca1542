add_library(gaitopt_objective STATIC
  budgeted_problem.cpp calibration_problem.cpp checks.cpp evaluation_fields.cpp gait_encoding.cpp gait_json.cpp
  gait2_problem.cpp gait_problem.cpp gait_settings.cpp
  objective_factory.cpp parse.cpp problem.cpp registry.cpp robust_gait2_problem.cpp robust_problem.cpp test_functions.cpp thread_pool.cpp)
add_library(gaitopt::objective ALIAS gaitopt_objective)
target_include_directories(gaitopt_objective PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gaitopt>)
target_link_libraries(gaitopt_objective PUBLIC gaitopt::sim Threads::Threads nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:gaitopt_warnings>)
install(FILES budgeted_problem.hpp calibration_problem.hpp checks.hpp evaluation_fields.hpp evaluator.hpp
  gait_encoding.hpp gait_json.hpp gait2_problem.hpp gait_problem.hpp
  fields.hpp gait_settings.hpp input_error.hpp objective_factory.hpp parse.hpp problem.hpp registry.hpp robust_gait2_problem.hpp robust_problem.hpp test_functions.hpp
  thread_pool.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/objective)

# The pagmo2 bridge: a Problem as a pagmo UDP, in its own library so only its users link pagmo.
add_library(gaitopt_pagmo STATIC pagmo/udp.cpp)
add_library(gaitopt::pagmo ALIAS gaitopt_pagmo)
target_link_libraries(gaitopt_pagmo PUBLIC gaitopt::objective Pagmo::pagmo PRIVATE $<BUILD_INTERFACE:gaitopt_warnings>)
install(FILES pagmo/udp.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/objective/pagmo)
