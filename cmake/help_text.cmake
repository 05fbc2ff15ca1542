# Writes the command reference that the package ships (share/doc/gaitopt/commands.txt): the
# output of `gaitopt --help` and of every command's --help, from the program just built.
# Usage: cmake -DGAITOPT=path/to/gaitopt -DOUT=file -P help_text.cmake
execute_process(COMMAND ${GAITOPT} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gaitopt --help failed (${rc})")
endif()
foreach(command evaluate optimize compare list sweep sensitivity replay calibrate summarize
                transfer reference landscape plot view report)
  execute_process(COMMAND ${GAITOPT} ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gaitopt ${command} --help failed (${rc})")
  endif()
  string(APPEND text "\n\n========== gaitopt ${command} ==========\n\n${help}")
endforeach()
file(WRITE ${OUT} "${text}")
