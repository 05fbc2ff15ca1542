find_package(benchmark REQUIRED)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE gaitopt::objective benchmark::benchmark gaitopt_warnings)

# The C++ baseline of python/bench/overhead.py.
add_executable(problem_call_bench problem_call_bench.cpp)
target_link_libraries(problem_call_bench PRIVATE gaitopt::objective benchmark::benchmark gaitopt_warnings)
# Soak over random and extreme genomes: failures by reason, NaN count, slowest evaluation, RSS.
add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE gaitopt::objective gaitopt_warnings)
# One robust evaluation (K instances) on 1 and 2 threads.
add_executable(robust_bench robust_bench.cpp)
target_link_libraries(robust_bench PRIVATE gaitopt::objective benchmark::benchmark gaitopt_warnings)
# The two-objective trace's hypervolume archive per evaluation, against one gait evaluation.
add_executable(hypervolume_bench hypervolume_bench.cpp)
target_link_libraries(hypervolume_bench PRIVATE gaitopt::results benchmark::benchmark gaitopt_warnings)
