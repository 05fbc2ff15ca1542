add_library(gaitopt_objective STATIC
  budgeted_problem.cpp gait_encoding.cpp gait_problem.cpp gait_settings.cpp objective_factory.cpp parse.cpp
  test_functions.cpp thread_pool.cpp)
add_library(gaitopt::objective ALIAS gaitopt_objective)
target_include_directories(gaitopt_objective PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitopt_objective PUBLIC gaitopt::sim Threads::Threads PRIVATE gaitopt_warnings)
