# crazysim check --syntax --json FILE: a machine-readable lint, nothing flown. Per file, in
# the order checked: its verdict ("ok" or "error"), its variants and its diagnostics with
# the run report's fields (severity, file, line, col, end_col, message, help, source_line).
# Run by CTest with -DCRAZYSIM, -DSRC, -DOUT_DIR.
set(dir ${OUT_DIR}/check_syntax_json)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/a_good.scn [=[
scenario "good"
duration 5 s
sweep latency in [0 ms, 20 ms]
radio { latency latency }
drone cf1 at (0, 0, 0) m
at 1 s: cf1.takeoff(height: 1 m)
]=])
file(WRITE ${dir}/b_bad.scn "scenario \"x\"\nduration 12 m\ndrone cf1 at (0, 0) m\n")

execute_process(COMMAND ${CRAZYSIM} check --syntax ${dir}/a_good.scn ${dir}/b_bad.scn
                        --json ${dir}/lint.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "--syntax --json with a bad file: exit ${rc}\n${out}\n${err}")
endif()
file(READ ${dir}/lint.json json)
string(JSON mode GET "${json}" mode)
string(JSON schema GET "${json}" schema)
string(JSON n LENGTH "${json}" files)
if(NOT mode STREQUAL "syntax" OR NOT schema EQUAL 1 OR NOT n EQUAL 2)
  message(FATAL_ERROR "lint report:\n${json}")
endif()
string(JSON has_runs ERROR_VARIABLE no_runs GET "${json}" scenarios)
if(NOT no_runs)
  message(FATAL_ERROR "the lint report has runs:\n${json}")
endif()

string(JSON f0 GET "${json}" files 0 file)
string(JSON v0 GET "${json}" files 0 verdict)
string(JSON variants GET "${json}" files 0 variants)
string(JSON d0 LENGTH "${json}" files 0 diagnostics)
if(NOT f0 MATCHES "a_good.scn$" OR NOT v0 STREQUAL "ok" OR NOT variants EQUAL 2 OR
   NOT d0 EQUAL 0)
  message(FATAL_ERROR "the good file: ${f0} ${v0} ${variants} variants, ${d0} diagnostics\n${json}")
endif()

string(JSON v1 GET "${json}" files 1 verdict)
string(JSON d1 LENGTH "${json}" files 1 diagnostics)
if(NOT v1 STREQUAL "error" OR d1 LESS 2)
  message(FATAL_ERROR "the bad file: ${v1}, ${d1} diagnostics\n${json}")
endif()
# The first diagnostic, field by field: `duration 12 m` is a length, not a time.
foreach(key severity file line col end_col message help source_line)
  string(JSON value ERROR_VARIABLE missing GET "${json}" files 1 diagnostics 0 ${key})
  if(missing)
    message(FATAL_ERROR "diagnostic without \"${key}\":\n${json}")
  endif()
  set(diag_${key} "${value}")
endforeach()
if(NOT diag_severity STREQUAL "error" OR NOT diag_file MATCHES "b_bad.scn$" OR
   NOT diag_line EQUAL 2 OR NOT diag_col EQUAL 10 OR NOT diag_end_col GREATER diag_col OR
   NOT diag_source_line STREQUAL "duration 12 m")
  message(FATAL_ERROR "first diagnostic: ${diag_severity} ${diag_file}:${diag_line}:"
                      "${diag_col}-${diag_end_col} '${diag_source_line}'\n${json}")
endif()
# The terminal output is the same as without --json.
if(NOT out MATCHES "a_good.scn: OK \\(syntax; 2 variants\\)" OR NOT err MATCHES "b_bad.scn:2:10: error: ")
  message(FATAL_ERROR "terminal output changed:\n${out}\n${err}")
endif()

# All good: exit 0, every verdict "ok"; a file without expectations is not "empty" here.
execute_process(COMMAND ${CRAZYSIM} check --syntax ${dir}/a_good.scn --json ${dir}/ok.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
file(READ ${dir}/ok.json all_ok)
string(JSON v GET "${all_ok}" files 0 verdict)
if(NOT rc EQUAL 0 OR NOT v STREQUAL "ok")
  message(FATAL_ERROR "all good: exit ${rc}, verdict ${v}\n${all_ok}\n${err}")
endif()
message(STATUS "check --syntax --json: a lint report per file")
