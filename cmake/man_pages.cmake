# Writes the command reference from the help text the program prints (no second copy), after each
# link: the man pages gaitopt(1) and gaitopt-COMMAND(1) for every command of the program's own
# table (`gaitopt --commands`; NAME from the help index's one-line summary, then the --help text
# verbatim), and commands.txt (`gaitopt --help` and every command's --help, which the package
# ships as share/doc/gaitopt/commands.txt).
# Usage: cmake -DGAITOPT=path/to/gaitopt -DVERSION=x.y.z -DOUT=dir -DTEXT=file -P man_pages.cmake
function(roff_escape text out)
  string(REPLACE "\\" "\\e" text "${text}")
  # A line that starts with '.' or '\'' would be a request: \& keeps it text.
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(man_page name summary body file)
  roff_escape("${body}" body)
  roff_escape("${summary}" summary)
  string(TOUPPER "${name}" upper)
  file(WRITE "${file}" ".TH ${upper} 1 \"\" \"gaitopt ${VERSION}\" \"User Commands\"\n"
    ".SH NAME\n${name} \\- ${summary}\n.SH DESCRIPTION\n.nf\n${body}\n.fi\n"
    ".SH SEE ALSO\n${SEE_ALSO}\n")
endfunction()

execute_process(COMMAND ${GAITOPT} --help OUTPUT_VARIABLE index RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gaitopt --help failed (${rc})")
endif()
execute_process(COMMAND ${GAITOPT} --commands OUTPUT_VARIABLE commands RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gaitopt --commands failed (${rc})")
endif()
string(REPLACE "\n" ";" commands "${commands}")
file(MAKE_DIRECTORY "${OUT}")
set(SEE_ALSO "")
foreach(command ${commands})
  string(APPEND SEE_ALSO "\\fBgaitopt-${command}\\fR(1), ")
endforeach()
string(APPEND SEE_ALSO "and the HTML documentation in /usr/share/doc/gaitopt/html when it is installed.")
man_page(gaitopt "compare optimizers on the simulated three-legged robot's gait" "${index}"
  "${OUT}/gaitopt.1")
set(text "${index}")
foreach(command ${commands})
  execute_process(COMMAND ${GAITOPT} ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gaitopt ${command} --help failed (${rc})")
  endif()
  string(APPEND text "\n\n========== gaitopt ${command} ==========\n\n${help}")
  # The command's one line in the help index: "  NAME  summary".
  string(REGEX MATCH "\n  ${command}  +([^\n]*)" line "${index}")
  set(summary "${CMAKE_MATCH_1}")
  man_page("gaitopt-${command}" "${summary}" "${help}" "${OUT}/gaitopt-${command}.1")
endforeach()
file(WRITE "${TEXT}" "${text}")
# The pages as Debian installs them: gzip -9n (no name or time stamp, so the bytes depend on the
# text alone).
file(GLOB pages "${OUT}/*.1")
foreach(page ${pages})
  execute_process(COMMAND gzip -9nkf "${page}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip -9n ${page} failed (${rc})")
  endif()
endforeach()
