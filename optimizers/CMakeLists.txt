add_library(gaitopt_optimizers STATIC
  ceres_refine.cpp chain.cpp cmaes.cpp evolution_strategy.cpp nlopt_catalogue.cpp nlopt_runner.cpp optimizer.cpp
  pagmo/algorithms.cpp pagmo/table.cpp corners.cpp random_search.cpp registry.cpp snes.cpp ssga.cpp xnes.cpp)
add_library(gaitopt::optimizers ALIAS gaitopt_optimizers)
target_include_directories(gaitopt_optimizers PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gaitopt>)
target_link_libraries(gaitopt_optimizers
  PUBLIC gaitopt::objective
  PRIVATE gaitopt::pagmo Eigen3::Eigen NLopt::nlopt Ceres::ceres $<BUILD_INTERFACE:gaitopt_warnings>)
# Public headers (nlopt_runner.hpp and pagmo/table.hpp are private: they need NLopt's and pagmo's
# headers).
install(FILES ceres_refine.hpp chain.hpp cmaes.hpp entry.hpp evolution_strategy.hpp nlopt_catalogue.hpp
  corners.hpp optimizer.hpp options.hpp random_search.hpp registry.hpp snes.hpp ssga.hpp xnes.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/optimizers)
install(FILES pagmo/algorithms.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitopt/optimizers/pagmo)
