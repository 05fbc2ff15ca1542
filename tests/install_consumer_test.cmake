# Installs the build tree into an empty temporary prefix, configures and builds
# examples/consumer against it from an empty build folder, and runs it (CTest script mode).
# -D: BUILD_DIR, SOURCE_DIR, WORK_DIR, CXX_COMPILER, LAUNCHER (may be empty).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/gaitopt lib/cmake/gaitopt/gaitoptConfig.cmake
          lib/cmake/gaitopt/gaitoptConfigVersion.cmake include/gaitopt/objective/problem.hpp
          include/gaitopt/objective/pagmo/udp.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install is missing ${f}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/gaitopt/optimizers/nlopt_runner.hpp)
  message(FATAL_ERROR "the private header nlopt_runner.hpp was installed")
endif()

set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_step("configure consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  ${launcher})
run_step("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("run consumer" ${WORK_DIR}/build/gait_consumer 200 sim.step_time=0.1 sim.settle_time=0.1)
message(STATUS "${step_output}")
foreach(expected "manual gait: fitness" "cmaes: 200 evaluations" "thread-local: yes"
    "pagmo.nsga2 on gait2: 40 evaluations")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "consumer output lacks '${expected}':\n${step_output}")
  endif()
endforeach()
# An optimizer of the consumer project in campaigns: a 3-seed campaign, interrupted and resumed
# with identical records, and against a reference field.
run_step("run campaign consumer" ${WORK_DIR}/build/campaign_consumer ${WORK_DIR}/campaigns)
message(STATUS "${step_output}")
foreach(expected "hill campaign: 6 runs" "records identical" "against the field: 3 runs, 2 optimizers reported")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "campaign consumer output lacks '${expected}':\n${step_output}")
  endif()
endforeach()
# The robust objective through the installed package: one evaluation walks 3 robot instances.
run_step("run consumer, robust" ${WORK_DIR}/build/gait_consumer 20 sim.step_time=0.1
  sim.settle_time=0.1 objective.robust=worst objective.instances=3)
message(STATUS "${step_output}")
foreach(expected "walks per evaluation: 3" "cmaes: 20 evaluations (60 walks)")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "consumer output lacks '${expected}':\n${step_output}")
  endif()
endforeach()
