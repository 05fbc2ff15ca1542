add_library(gaitopt_optimizers STATIC
  ceres_refine.cpp chain.cpp cmaes.cpp evolution_strategy.cpp nlopt_catalogue.cpp nlopt_runner.cpp optimizer.cpp
  pagmo/algorithms.cpp pagmo/table.cpp corners.cpp random_search.cpp registry.cpp snes.cpp ssga.cpp xnes.cpp)
add_library(gaitopt::optimizers ALIAS gaitopt_optimizers)
target_include_directories(gaitopt_optimizers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gaitopt>)
target_link_libraries(gaitopt_optimizers
  PUBLIC gaitopt::objective
  PRIVATE gaitopt::pagmo Eigen3::Eigen NLopt::nlopt Ceres::ceres $<BUILD_INTERFACE:gaitopt_warnings>)
# Public headers: every .hpp of the folder but nlopt_runner.hpp and pagmo/table.hpp (private: they
# need NLopt's and pagmo's headers).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/optimizers COMPONENT dev
  FILES_MATCHING PATTERN "*.hpp" PATTERN "nlopt_runner.hpp" EXCLUDE PATTERN "table.hpp" EXCLUDE)
