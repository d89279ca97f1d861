# Runs one command and checks its exit status and what it printed. A CTest helper:
#   cmake -DCMD=<program>|<arg>|... -DEXPECT_RC=<status> [-DEXPECT_REGEX=<regex>]
#         [-DEXPECT_STREAM=stdout|stderr] -P cli_check.cmake
# CMD separates the program and its arguments with '|' (a ';' would be split by add_test).
# EXPECT_REGEX (CMake regex syntax) must match the chosen stream, by default stdout and
# stderr together. The test fails with both streams printed.
if(NOT DEFINED CMD OR NOT DEFINED EXPECT_RC)
  message(FATAL_ERROR "cli_check.cmake needs -DCMD=... and -DEXPECT_RC=...")
endif()
string(REPLACE "|" ";" command "${CMD}")
execute_process(COMMAND ${command}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
set(report "command: ${command}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
if(NOT "${status}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit status '${status}', expected ${EXPECT_RC}\n${report}")
endif()
if(NOT "${EXPECT_REGEX}" STREQUAL "")
  if("${EXPECT_STREAM}" STREQUAL "")
    set(text "${out}${err}")
  elseif(EXPECT_STREAM STREQUAL "stdout")
    set(text "${out}")
  elseif(EXPECT_STREAM STREQUAL "stderr")
    set(text "${err}")
  else()
    message(FATAL_ERROR "EXPECT_STREAM is '${EXPECT_STREAM}'; expected stdout or stderr")
  endif()
  if(NOT text MATCHES "${EXPECT_REGEX}")
    message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'\n${report}")
  endif()
endif()
