# `crazysim merge`: joins shard reports in report order whatever the order of its inputs,
# writes JUnit too, refuses overlapping shards and unreadable input (exit 2).
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
set(data ${SRC}/tests/cli/data)
set(dir ${OUT_DIR}/merge)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

execute_process(COMMAND ${CRAZYSIM} merge ${data}/shard_1.json ${data}/shard_2.json
                --json ${dir}/ab.json --junit ${dir}/ab.xml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)  # shard_2 holds a run with errors
  message(FATAL_ERROR "merge: exit ${rc}, expected 2\n${out}${err}")
endif()
if(NOT out MATCHES "merged 2 reports: 4 runs: 2 pass, 1 fail, 1 error")
  message(FATAL_ERROR "merge: unexpected summary: ${out}")
endif()
execute_process(COMMAND ${CRAZYSIM} merge ${data}/shard_2.json ${data}/shard_1.json
                --json ${dir}/ba.json RESULT_VARIABLE rc OUTPUT_QUIET)
file(READ ${dir}/ab.json ab)
file(READ ${dir}/ba.json ba)
if(NOT ab STREQUAL ba)
  message(FATAL_ERROR "merge: the order of the inputs changed the report")
endif()

# Report order: by file, then variant in natural order.
string(JSON n LENGTH "${ab}" scenarios)
set(order "")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON f GET "${ab}" scenarios ${i} file)
  string(JSON v GET "${ab}" scenarios ${i} variant)
  list(APPEND order "${f}[${v}]")
endforeach()
set(expected "scenarios/a.scn[latency=20ms];scenarios/a.scn[latency=100ms];scenarios/b.scn[];scenarios/c.scn[]")
if(NOT order STREQUAL expected)
  message(FATAL_ERROR "merge: order ${order}\nexpected ${expected}")
endif()

file(READ ${dir}/ab.xml xml)
foreach(part "<testsuites name=\"crazysim\" tests=\"7\" failures=\"1\" errors=\"1\""
             "classname=\"scenarios.a[latency=100ms]\" name=\"apart\"" "<failure message=\"margin -0.042123 m at 4.2 s (cf1, cf2)\"")
  string(FIND "${xml}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "merge: JUnit lacks ${part}\n${xml}")
  endif()
endforeach()

# A run in two shards is an error.
execute_process(COMMAND ${CRAZYSIM} merge ${data}/shard_1.json ${data}/shard_1.json
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "is in both")
  message(FATAL_ERROR "merge: overlapping shards gave exit ${rc}: ${err}")
endif()
# So is a file that is not a report.
file(WRITE ${dir}/bad.json "{\"schema\": 1, \"crazysim\": \"0\", \"scenarios\": [{\"file\": 3}]}")
execute_process(COMMAND ${CRAZYSIM} merge ${dir}/bad.json ${dir}/missing.json
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad.json: .*is not a string" OR NOT err MATCHES "cannot read .*missing.json")
  message(FATAL_ERROR "merge: bad input gave exit ${rc}: ${err}")
endif()
message(STATUS "merge: ok")
