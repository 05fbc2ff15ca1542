# Writes the command reference that the package ships (share/doc/gaitopt/commands.txt): the
# output of `gaitopt --help` and of every command's --help, from the program just built; the
# commands come from the program's own table (`gaitopt --commands`, app/commands.cpp).
# Usage: cmake -DGAITOPT=path/to/gaitopt -DOUT=file -P help_text.cmake
execute_process(COMMAND ${GAITOPT} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gaitopt --help failed (${rc})")
endif()
execute_process(COMMAND ${GAITOPT} --commands OUTPUT_VARIABLE commands RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gaitopt --commands failed (${rc})")
endif()
string(REPLACE "\n" ";" commands "${commands}")
foreach(command ${commands})
  execute_process(COMMAND ${GAITOPT} ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gaitopt ${command} --help failed (${rc})")
  endif()
  string(APPEND text "\n\n========== gaitopt ${command} ==========\n\n${help}")
endforeach()
file(WRITE ${OUT} "${text}")
