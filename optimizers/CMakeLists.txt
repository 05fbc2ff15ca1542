add_library(gaitopt_optimizers STATIC
  ceres_refine.cpp chain.cpp cmaes.cpp crs2.cpp isres.cpp nlopt_runner.cpp optimizer.cpp
  random_search.cpp registry.cpp ssga.cpp)
add_library(gaitopt::optimizers ALIAS gaitopt_optimizers)
target_include_directories(gaitopt_optimizers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitopt_optimizers
  PUBLIC gaitopt::objective
  PRIVATE Eigen3::Eigen NLopt::nlopt Ceres::ceres gaitopt_warnings)
