# crazysim check --syntax: checks files without flying them (0 or 2), and hostile files
# (NUL bytes, invalid UTF-8, 200 kB lines, 20000 nested parentheses, random bytes) exit 2
# with a located diagnostic, never a crash or a hang.
function(expect_exit code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(STDOUT "${out}" PARENT_SCOPE)
  set(STDERR "${err}" PARENT_SCOPE)
endfunction()

set(dir ${OUT_DIR}/check_syntax)
file(MAKE_DIRECTORY ${dir})

expect_exit(0 check --syntax ${SRC}/scenarios/show.scn)
if(NOT STDOUT MATCHES "show.scn: OK \\(syntax; 1 variant\\)")
  message(FATAL_ERROR "--syntax printed:\n${STDOUT}")
endif()

file(WRITE ${dir}/sweep.scn [=[
scenario "sweep"
duration 5 s
sweep latency in [0 ms, 20 ms, 50 ms]
radio { latency latency }
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m)
]=])
expect_exit(0 check --syntax ${dir}/sweep.scn)
if(NOT STDOUT MATCHES "3 variants")
  message(FATAL_ERROR "--syntax printed:\n${STDOUT}")
endif()

file(WRITE ${dir}/bad.scn "scenario \"x\"\nduration 12 m\ndrone cf1 at (0, 0) m\n")
expect_exit(2 check --syntax ${dir}/bad.scn)
if(NOT STDERR MATCHES "bad.scn:2:10: error: .*bad.scn:3:14: error: ")
  message(FATAL_ERROR "not every error was reported:\n${STDERR}")
endif()

foreach(name nul invalid_utf8 garbage)
  expect_exit(2 check --syntax ${SRC}/tests/dsl/hostile/${name}.scn)
  if(NOT STDERR MATCHES "${name}.scn:[0-9]+:[0-9]+: error: ")
    message(FATAL_ERROR "${name}: no located diagnostic:\n${STDERR}")
  endif()
endforeach()

string(REPEAT "x" 200000 long)
file(WRITE ${dir}/long_line.scn "scenario \"long\"\nlet ${long} = 1 m +\n")
string(REPEAT "(" 20000 open)
string(REPEAT ")" 20000 close)
file(WRITE ${dir}/parens.scn "scenario \"deep\"\nlet x = ${open}1${close}\n")
foreach(name long_line parens)
  expect_exit(2 check ${dir}/${name}.scn)
  if(NOT STDERR MATCHES "${name}.scn:[0-9]+:[0-9]+: error: ")
    message(FATAL_ERROR "${name}: no located diagnostic:\n${STDERR}")
  endif()
endforeach()
