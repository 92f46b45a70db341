# The command line's own errors a newcomer meets: a wrong option value is named with what it
# must be, in one line (CLI11's PositiveNumber printed the largest double in full).
# Run by CTest with -DCRAZYSIM, -DSRC, -DOUT_DIR.
function(expect_exit code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} WORKING_DIRECTORY ${SRC} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(STDERR "${err}" PARENT_SCOPE)
endfunction()

# A speed the pacer cannot keep (1e-300 overflowed its clock and ran flat out) is refused.
foreach(speed 0 -1 1e-300 0.0009 10001 inf nan 1e999 fast)
  expect_exit(2 serve scenarios/show.scn --speed ${speed})
  if(NOT STDERR MATCHES "--speed: must be a number from 0.001 to 10000, got '${speed}'"
     OR STDERR MATCHES "17976931")
    message(FATAL_ERROR "serve --speed ${speed} printed:\n${STDERR}")
  endif()
endforeach()
expect_exit(2 serve scenarios/show.scn -j 0)
if(NOT STDERR MATCHES "--jobs: must be a number above 0, got '0'")
  message(FATAL_ERROR "serve -j 0 printed:\n${STDERR}")
endif()
# --threads, serve's old name of -j, still works (hidden from --help).
expect_exit(2 serve scenarios/show.scn --threads 0)
if(NOT STDERR MATCHES "must be a number above 0, got '0'")
  message(FATAL_ERROR "serve --threads 0 printed:\n${STDERR}")
endif()
expect_exit(2 check scenarios/show.scn --timeout 0)
if(NOT STDERR MATCHES "--timeout: must be a number above 0, got '0'")
  message(FATAL_ERROR "check --timeout 0 printed:\n${STDERR}")
endif()

# A subcommand that needs one of its own names them (CLI11: "A subcommand is required").
expect_exit(2 firmware)
if(NOT STDERR MATCHES "crazysim firmware: which one\\? params, logs, markdown")
  message(FATAL_ERROR "crazysim firmware printed:\n${STDERR}")
endif()
expect_exit(2 app)
if(NOT STDERR MATCHES "crazysim app: which one\\? build, sdk")
  message(FATAL_ERROR "crazysim app printed:\n${STDERR}")
endif()
