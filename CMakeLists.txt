cmake_minimum_required(VERSION 3.20)
project(gaitopt VERSION 0.2.0 LANGUAGES CXX)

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
option(GAITOPT_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang++ only)" OFF)
option(GAITOPT_FUZZ_REPLAY "Build the fuzz targets without libFuzzer and test their seed corpora" ON)
# Sanitizer builds (CMakePresets.json: asan, tsan): every target, first report fatal.
set(GAITOPT_SANITIZE "" CACHE STRING "-fsanitize= list for every target: address,undefined | thread")

if(GAITOPT_SANITIZE)
  add_compile_options(-fsanitize=${GAITOPT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GAITOPT_SANITIZE})
endif()
# Eigen assumes glibc's malloc is 16-byte aligned except under __SANITIZE_ADDRESS__, where it
# switches to its own aligned malloc/free. Debian's libpagmo and libceres are built without ASan
# and allocate Eigen storage with plain malloc, which our instrumented code would then free with
# Eigen's own free (a heap-buffer-overflow in pagmo::xnes::~xnes, inlined here). Every translation
# unit keeps the libraries' rule: ASan's malloc is 16-byte aligned on x86_64 too (checked for
# every size from 1 to 4,999 bytes).
if(GAITOPT_SANITIZE MATCHES "address" OR GAITOPT_BUILD_FUZZERS)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(GAITOPT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAITOPT_BUILD_FUZZERS needs clang++ (libFuzzer): configure with CXX=clang++")
  endif()
  # The libraries get coverage instrumentation; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# The shipped reference fields are gzip files (results/reference_archive).
find_package(ZLIB REQUIRED)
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
find_package(Pagmo REQUIRED)
include(GNUInstallDirs)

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

# The shipped files (viewer, report page, plot and video scripts, the paper's targets, robot
# files, examples), laid out in the build tree as in an install, share/gaitopt/: the program and
# the Python module find them next to themselves (results/share.hpp), never through this source
# path.
set(GAITOPT_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/gaitopt)
set(GAITOPT_SHARED_SCRIPTS scripts/plot.py scripts/plot_analysis.py scripts/plot_common.py
  scripts/video.py scripts/cdp.py)
list(TRANSFORM GAITOPT_SHARED_SCRIPTS PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE gaitopt_script_paths)
add_custom_target(gaitopt_share ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/data
          ${PROJECT_BINARY_DIR}/share/gaitopt/data
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/examples
          ${PROJECT_BINARY_DIR}/share/gaitopt/examples
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/gaitopt/scripts
  COMMAND ${CMAKE_COMMAND} -E copy ${gaitopt_script_paths} ${PROJECT_BINARY_DIR}/share/gaitopt/scripts
  COMMENT "Laying out build/share/gaitopt" VERBATIM)
install(DIRECTORY data/ DESTINATION ${GAITOPT_SHARE_DIR}/data COMPONENT runtime)
install(DIRECTORY examples/ DESTINATION ${GAITOPT_SHARE_DIR}/examples COMPONENT runtime
  USE_SOURCE_PERMISSIONS)
# The scripts the program runs are executable; the modules they import are not.
install(PROGRAMS scripts/plot.py scripts/video.py DESTINATION ${GAITOPT_SHARE_DIR}/scripts
  COMPONENT runtime)
install(FILES scripts/plot_analysis.py scripts/plot_common.py scripts/cdp.py
  DESTINATION ${GAITOPT_SHARE_DIR}/scripts COMPONENT runtime)
install(FILES CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

add_subdirectory(sim)
add_subdirectory(objective)
add_subdirectory(optimizers)
add_subdirectory(results)
add_subdirectory(experiments)
add_subdirectory(mpi)
add_subdirectory(app)

# The installed CMake package: find_package(gaitopt) gives gaitopt::sim, ::objective, ::pagmo,
# ::optimizers, ::results and ::experiments (static libraries carrying their dependencies), plus the CLI.
include(CMakePackageConfigHelpers)
foreach(layer sim objective pagmo optimizers results experiments)
  set_target_properties(gaitopt_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()
install(TARGETS gaitopt_sim gaitopt_objective gaitopt_pagmo gaitopt_optimizers gaitopt_results
  gaitopt_experiments
  EXPORT gaitoptTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(TARGETS gaitopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
set(GAITOPT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaitopt)
install(EXPORT gaitoptTargets NAMESPACE gaitopt:: DESTINATION ${GAITOPT_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(cmake/gaitoptConfig.cmake.in ${PROJECT_BINARY_DIR}/gaitoptConfig.cmake
  INSTALL_DESTINATION ${GAITOPT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gaitoptConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gaitoptConfig.cmake ${PROJECT_BINARY_DIR}/gaitoptConfigVersion.cmake
  DESTINATION ${GAITOPT_CMAKE_DIR} COMPONENT dev)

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
if(GAITOPT_BUILD_FUZZERS OR (GAITOPT_BUILD_TESTS AND GAITOPT_FUZZ_REPLAY))
  add_subdirectory(tests/fuzz)
endif()

# The Debian packages (cpack -G DEB): gaitopt, libgaitopt-dev, python3-gaitopt, gaitopt-doc.
include(cmake/packaging.cmake)

