# The MPI piece: with MPI (GAITOPT_WITH_MPI found it) the pool over every rank, otherwise the
# same interface for processes that are always alone.
if(GAITOPT_MPI_FOUND)
  add_library(gaitopt_mpi STATIC mpi_session.cpp)
  target_link_libraries(gaitopt_mpi PUBLIC gaitopt::objective PRIVATE MPI::MPI_CXX
    nlohmann_json::nlohmann_json gaitopt_warnings)
  target_compile_definitions(gaitopt_mpi PUBLIC GAITOPT_HAVE_MPI=1)
else()
  add_library(gaitopt_mpi STATIC mpi_none.cpp)
  target_link_libraries(gaitopt_mpi PUBLIC gaitopt::objective PRIVATE gaitopt_warnings)
endif()
add_library(gaitopt::mpi ALIAS gaitopt_mpi)
target_include_directories(gaitopt_mpi PUBLIC ${PROJECT_SOURCE_DIR})
