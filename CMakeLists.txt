cmake_minimum_required(VERSION 3.20)
project(gaitopt VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (a shared object) as well as the executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GAITOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAITOPT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GAITOPT_BUILD_PYTHON "Build the Python module gaitopt (needs pybind11-dev)" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# MPI scale-out (mpi/): AUTO uses MPI when CMake's FindMPI finds it, ON requires it, OFF skips.
set(GAITOPT_WITH_MPI AUTO CACHE STRING "Build the MPI evaluation pool: AUTO, ON or OFF")
set_property(CACHE GAITOPT_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(GAITOPT_MPI_FOUND FALSE)
if(NOT GAITOPT_WITH_MPI STREQUAL "OFF")
  if(GAITOPT_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI COMPONENTS CXX)
  endif()
  set(GAITOPT_MPI_FOUND ${MPI_CXX_FOUND})
endif()
message(STATUS "gaitopt MPI pool: ${GAITOPT_MPI_FOUND}")

# Warnings for the project's own targets.
add_library(gaitopt_warnings INTERFACE)
target_compile_options(gaitopt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Build facts recorded in every run's context block.
execute_process(COMMAND git describe --always --dirty --abbrev=12 WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE GAITOPT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GAITOPT_GIT_REVISION)
  set(GAITOPT_GIT_REVISION "unknown")
endif()
# Re-configure (and so re-stamp the revision) whenever a commit moves HEAD.
foreach(git_file .git/HEAD .git/index)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${git_file})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${git_file})
  endif()
endforeach()

add_subdirectory(sim)
add_subdirectory(objective)
add_subdirectory(optimizers)
add_subdirectory(results)
add_subdirectory(mpi)
add_subdirectory(app)

if(GAITOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): python/ registers its pytest files with CTest.
if(GAITOPT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GAITOPT_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
