# crazysim check: the showcase passes (0), an expectation that cannot hold fails (1),
# a quantity of the wrong dimension is an error (2) located at its line and column.
function(expect_exit code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
  set(ERR "${err}" PARENT_SCOPE)
endfunction()

expect_exit(0 check ${SRC}/scenarios/show.scn)
if(NOT OUT MATCHES "PASS")
  message(FATAL_ERROR "no PASS verdict in:\n${OUT}")
endif()

file(WRITE ${OUT_DIR}/cant_hold.scn [=[
scenario "a ceiling below the takeoff height"
duration 5 s
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
expect altitude(cf1) <= 0.5 m
]=])
expect_exit(1 check ${OUT_DIR}/cant_hold.scn)
if(NOT OUT MATCHES "cant_hold.scn:5: fail")
  message(FATAL_ERROR "the failing line is not reported:\n${OUT}")
endif()

file(WRITE ${OUT_DIR}/bad_unit.scn [=[
scenario "duration in metres"
duration 12 m
drone cf1 at (0, 0, 0) m
]=])
expect_exit(2 check ${OUT_DIR}/bad_unit.scn)
if(NOT ERR MATCHES "bad_unit.scn:2:10: error: ")
  message(FATAL_ERROR "no located diagnostic:\n${ERR}")
endif()
if(NOT ERR MATCHES "\nduration 12 m\n         \\^")
  message(FATAL_ERROR "no source line with a caret:\n${ERR}")
endif()

expect_exit(0 --version)
if(NOT OUT MATCHES "crazysim [0-9]")
  message(FATAL_ERROR "--version printed: ${OUT}")
endif()
expect_exit(0 --help)
