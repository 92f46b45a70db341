# docs/report-schema.json describes every JSON report crazysim writes: a suite with a pass,
# a failure, an error, an expected failure and an empty run, in two shards and merged; seed
# statistics; a lint report (--syntax). Each is validated by
# tests/cli/scripts/json_schema_subset.py (stdlib only; the jsonschema package too when
# installed), and a report with a wrong verdict or an unknown key is refused.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
find_program(PYTHON3 python3 REQUIRED)
set(schema ${SRC}/docs/report-schema.json)
set(validator ${SRC}/tests/cli/scripts/json_schema_subset.py)
set(dir ${OUT_DIR}/report_schema)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir}/suite)
set(head "duration 2 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 1 s)\n")
file(WRITE ${dir}/suite/pass.scn "scenario \"holds\"\n${head}expect altitude(cf1) <= 1 m\n")
file(WRITE ${dir}/suite/fail.scn "scenario \"breaks\"\n${head}expect altitude(cf1) <= 0.2 m\n")
file(WRITE ${dir}/suite/xfail.scn
     "scenario \"breaks as declared\"\n${head}expect altitude(cf1) <= 0.2 m fails\n")
file(WRITE ${dir}/suite/empty.scn "scenario \"nothing expected\"\n${head}")
file(WRITE ${dir}/suite/error.scn "scenario \"broken\"\nduration 2 m\n")

function(crazysim)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET
                  TIMEOUT 300)
  if(rc GREATER 5)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}")
  endif()
endfunction()
crazysim(check ${dir}/suite -j 2 --json ${dir}/all.json)
crazysim(check ${dir}/suite --shard 1/2 --json ${dir}/s1.json)
crazysim(check ${dir}/suite --shard 2/2 --json ${dir}/s2.json)
crazysim(merge ${dir}/s1.json ${dir}/s2.json --json ${dir}/merged.json)
crazysim(check ${dir}/suite --syntax --json ${dir}/syntax.json)
crazysim(check ${SRC}/tests/cli/data/seed_statistics.scn -j 2 --json ${dir}/seeds.json)
set(reports all s1 s2 merged syntax seeds)
list(TRANSFORM reports PREPEND ${dir}/)
list(TRANSFORM reports APPEND .json)
foreach(r ${reports})
  if(NOT EXISTS ${r})
    message(FATAL_ERROR "no report ${r}")
  endif()
endforeach()
execute_process(COMMAND ${PYTHON3} ${validator} ${schema} ${reports}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "reports the schema refuses (exit ${rc}):\n${out}${err}")
endif()

# Not a rubber stamp: a wrong verdict and an undocumented key are refused.
file(READ ${dir}/all.json json)
string(JSON bad SET "${json}" scenarios 0 verdict "\"maybe\"")
file(WRITE ${dir}/bad_verdict.json "${bad}")
string(JSON bad SET "${json}" scenarios 0 flaky "true")
file(WRITE ${dir}/bad_key.json "${bad}")
foreach(b bad_verdict bad_key)
  execute_process(COMMAND ${PYTHON3} ${validator} ${schema} ${dir}/${b}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "the schema accepts ${b}.json (exit ${rc}):\n${out}${err}")
  endif()
endforeach()
message(STATUS "JSON reports valid against docs/report-schema.json")
