# Runs a command and checks its exit code and its output (stdout and stderr together):
#   cmake -DEXPECT_RC=<code> [-DEXPECT1=<regex> ... -DEXPECT5=<regex>] [-DREJECT=<regex>]
#         -P CheckCommand.cmake -- <command> [arguments...]
# Used by the granoo.cli.* tests, where PASS_REGULAR_EXPRESSION alone would ignore the exit code.
set(_command)
set(_after_separator FALSE)
math(EXPR _last "${CMAKE_ARGC} - 1")
foreach(_i RANGE ${_last})
  if(_after_separator)
    list(APPEND _command "${CMAKE_ARGV${_i}}")
  elseif("${CMAKE_ARGV${_i}}" STREQUAL "--")
    set(_after_separator TRUE)
  endif()
endforeach()
if(NOT _command)
  message(FATAL_ERROR "CheckCommand.cmake: no command after --")
endif()

execute_process(COMMAND ${_command}
                RESULT_VARIABLE _rc
                OUTPUT_VARIABLE _out
                ERROR_VARIABLE _err)
set(_all "${_out}${_err}")
string(REPLACE ";" " " _shown "${_command}")

if(DEFINED EXPECT_RC AND NOT "${_rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "'${_shown}' exited with ${_rc}, expected ${EXPECT_RC}; output:\n${_all}")
endif()
foreach(_n 1 2 3 4 5)
  if(DEFINED EXPECT${_n} AND NOT _all MATCHES "${EXPECT${_n}}")
    message(FATAL_ERROR "'${_shown}': output does not match '${EXPECT${_n}}'; output:\n${_all}")
  endif()
endforeach()
if(DEFINED REJECT AND _all MATCHES "${REJECT}")
  message(FATAL_ERROR "'${_shown}': output matches '${REJECT}'; output:\n${_all}")
endif()
message(STATUS "'${_shown}' exited with ${_rc} as expected")
