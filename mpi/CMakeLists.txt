# The MPI piece: with MPI (GAITOPT_WITH_MPI found it) the pool over every rank, otherwise the
# same interface for processes that are always alone. The wire format needs no MPI (it is
# tested in every build).
add_library(gaitopt_mpi_wire STATIC mpi_wire.cpp)
target_link_libraries(gaitopt_mpi_wire PUBLIC gaitopt::objective PRIVATE
  nlohmann_json::nlohmann_json gaitopt_warnings)
target_include_directories(gaitopt_mpi_wire PUBLIC ${PROJECT_SOURCE_DIR})
add_library(gaitopt::mpi_wire ALIAS gaitopt_mpi_wire)
if(GAITOPT_MPI_FOUND)
  add_library(gaitopt_mpi STATIC mpi_session.cpp mpi_pool.cpp mpi_worker.cpp)
  target_link_libraries(gaitopt_mpi PUBLIC gaitopt::objective PRIVATE gaitopt_mpi_wire
    MPI::MPI_CXX gaitopt_warnings)
  target_compile_definitions(gaitopt_mpi PUBLIC GAITOPT_HAVE_MPI=1)
else()
  add_library(gaitopt_mpi STATIC mpi_none.cpp)
  target_link_libraries(gaitopt_mpi PUBLIC gaitopt::objective PRIVATE gaitopt_warnings)
endif()
add_library(gaitopt::mpi ALIAS gaitopt_mpi)
target_include_directories(gaitopt_mpi PUBLIC ${PROJECT_SOURCE_DIR})
