# SIGINT or SIGTERM (Ctrl-C, a CI job's timeout) during a suite: check stops starting runs,
# abandons the running ones, writes every report with what finished, marked incomplete
# (JSON "incomplete": true and the runs not flown; JUnit an error testcase, still valid
# against Jenkins' schema), and exits 128 + the signal (130, 143); no run is lost without
# a trace, and merge refuses the incomplete shard.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
find_program(TIMEOUT timeout REQUIRED)
find_program(XMLLINT xmllint REQUIRED)
find_program(PYTHON3 python3 REQUIRED)
set(dir ${OUT_DIR}/check_interrupt)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(heights "")
foreach(i RANGE 1 20)
  math(EXPR cm "30 + ${i}")
  list(APPEND heights "0.${cm} m")
endforeach()
string(REPLACE ";" ", " heights "${heights}")
file(WRITE ${dir}/long.scn "scenario \"a long sweep\"\nduration 60 s\nsweep h in [${heights}]\n"
     "drone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: h, duration: 1 s)\n"
     "expect altitude(cf1) <= 1 m\n")

foreach(case "INT;130" "TERM;143")
  list(GET case 0 sig)
  list(GET case 1 code)
  # --preserve-status: timeout exits with crazysim's code, not its own 124.
  execute_process(COMMAND ${TIMEOUT} --preserve-status -s ${sig} 3 ${CRAZYSIM} check
                          ${dir}/long.scn -j 1 --shard 1/1 --json ${dir}/${sig}.json
                          --junit ${dir}/${sig}.xml --report ${dir}/${sig}.html
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "SIG${sig}: exit ${rc}, expected ${code}\n${out}${err}")
  endif()
  if(NOT err MATCHES "stopped by SIG${sig}: [0-9]+ runs? not flown; writing the reports"
     OR NOT out MATCHES "not flown \\(stopped by SIG${sig}\\); .* -> INCOMPLETE\n")
    message(FATAL_ERROR "SIG${sig}: what it said:\n${out}${err}")
  endif()
  file(READ ${dir}/${sig}.json json)
  string(JSON incomplete GET "${json}" incomplete)
  string(JSON signal GET "${json}" interrupted signal)
  string(JSON flown LENGTH "${json}" scenarios)
  string(JSON not_flown LENGTH "${json}" interrupted not_flown)
  math(EXPR total "${flown} + ${not_flown}")
  if(NOT incomplete STREQUAL "ON" OR NOT signal STREQUAL "SIG${sig}" OR NOT total EQUAL 20
     OR not_flown EQUAL 0)
    message(FATAL_ERROR "SIG${sig}: incomplete=${incomplete} signal=${signal}, ${flown} flown + "
                        "${not_flown} not flown (expected 20 in all)\n${json}")
  endif()
  execute_process(COMMAND ${XMLLINT} --noout --schema ${SRC}/tests/cli/data/jenkins-junit.xsd
                          ${dir}/${sig}.xml RESULT_VARIABLE rc ERROR_VARIABLE err)
  file(READ ${dir}/${sig}.xml xml)
  if(NOT rc EQUAL 0 OR NOT xml MATCHES "<error message=\"incomplete: stopped by SIG${sig}; ${not_flown} runs? not flown\"")
    message(FATAL_ERROR "SIG${sig}: the JUnit report (xmllint exit ${rc}: ${err}):\n${xml}")
  endif()
  execute_process(COMMAND ${PYTHON3} ${SRC}/tests/cli/scripts/json_schema_subset.py
                          ${SRC}/docs/report-schema.json ${dir}/${sig}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "SIG${sig}: the incomplete report is not valid against the schema:\n${out}")
  endif()
  file(READ ${dir}/${sig}.html html)
  if(NOT html MATCHES "<strong>Incomplete</strong>: stopped by SIG${sig}; ${not_flown} runs? not flown")
    message(FATAL_ERROR "SIG${sig}: the HTML report does not say it is incomplete")
  endif()
  execute_process(COMMAND ${CRAZYSIM} merge ${dir}/${sig}.json --json ${dir}/merged.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "is incomplete \\(shard 1/1, stopped by SIG${sig}\\)")
    message(FATAL_ERROR "merge of an incomplete shard: exit ${rc}\n${out}${err}")
  endif()
endforeach()
message(STATUS "interrupted suites: incomplete reports, exit 130/143, merge refuses them")
