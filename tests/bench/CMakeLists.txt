find_package(benchmark REQUIRED)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE gaitopt::objective benchmark::benchmark gaitopt_warnings)

# The C++ baseline of python/bench/overhead.py.
add_executable(problem_call_bench problem_call_bench.cpp)
target_link_libraries(problem_call_bench PRIVATE gaitopt::objective benchmark::benchmark gaitopt_warnings)
