# Shards that cannot lose a file: membership is by each file's path relative to the folder
# named on the command line, so `dir`, `./dir/` and an absolute path in another checkout
# split a suite alike; every report records its shard and the suite's input list, and
# `merge` refuses (exit 2) shards that miss part of the suite, repeat one, or come from
# different suites. Run by CTest with -DCRAZYSIM, -DSRC, -DOUT_DIR.
function(expect_exit code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 300 WORKING_DIRECTORY ${work})
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(STDERR "${err}" PARENT_SCOPE)
endfunction()

function(expect_match text pattern)
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "no match for '${pattern}' in:\n${text}")
  endif()
endfunction()

# The files a report's runs came from, by name, sorted.
function(run_names json out)
  file(READ ${json} text)
  string(JSON n LENGTH "${text}" scenarios)
  set(names "")
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON f GET "${text}" scenarios ${i} file)
      get_filename_component(f "${f}" NAME)
      list(APPEND names "${f}")
    endforeach()
  endif()
  list(SORT names)
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

set(work ${OUT_DIR}/shard_cover)
file(REMOVE_RECURSE ${work})
# Two checkouts of one suite in different places (as CI runners have them).
set(head "duration 1 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 0.5 s)\nexpect altitude(cf1) <= 1 m\n")
foreach(checkout a/builds/x1 b/y2)
  foreach(name one two three four five six seven eight)
    file(WRITE ${work}/${checkout}/suite/${name}.scn "scenario \"${name}\"\n${head}")
  endforeach()
  file(WRITE ${work}/${checkout}/suite/deep/nine.scn "scenario \"nine\"\n${head}")
endforeach()

# Each shard of 4: relative in one checkout, absolute with a trailing slash in the other,
# `./` in the first again: the same files every time.
set(all "")
foreach(k 1 2 3 4)
  execute_process(COMMAND ${CRAZYSIM} check a/builds/x1/suite --shard ${k}/4 --quiet
                          --json ${work}/rel${k}.json
                  WORKING_DIRECTORY ${work} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  execute_process(COMMAND ${CRAZYSIM} check ${work}/b/y2/suite/ --shard ${k}/4 --quiet
                          --json ${work}/abs${k}.json
                  WORKING_DIRECTORY ${work} RESULT_VARIABLE rc2 OUTPUT_QUIET ERROR_QUIET)
  execute_process(COMMAND ${CRAZYSIM} check ./a/builds/x1/suite/ --shard ${k}/4 --quiet
                          --json ${work}/dot${k}.json
                  WORKING_DIRECTORY ${work} RESULT_VARIABLE rc3 OUTPUT_QUIET ERROR_QUIET)
  run_names(${work}/rel${k}.json rel)
  run_names(${work}/abs${k}.json abs)
  run_names(${work}/dot${k}.json dot)
  if(NOT rel STREQUAL abs OR NOT rel STREQUAL dot)
    message(FATAL_ERROR "shard ${k}/4 differs by spelling: '${rel}' vs '${abs}' vs '${dot}'")
  endif()
  list(APPEND all ${rel})
endforeach()
list(LENGTH all count)
list(REMOVE_DUPLICATES all)
list(LENGTH all distinct)
if(NOT count EQUAL 9 OR NOT distinct EQUAL 9)
  message(FATAL_ERROR "4 shards flew ${count} runs of ${distinct} files, not each of 9 once")
endif()
file(READ ${work}/rel1.json one)
string(JSON shard GET "${one}" suite shard)
string(JSON inputs LENGTH "${one}" suite inputs)
string(JSON deep GET "${one}" suite inputs 0)
if(NOT shard STREQUAL "1/4" OR NOT inputs EQUAL 9 OR NOT deep STREQUAL "deep/nine.scn")
  message(FATAL_ERROR "suite manifest: shard ${shard}, ${inputs} inputs, first ${deep}")
endif()

# Merge: all four from the two checkouts is the whole suite; three of four, or one twice,
# or a shard of another suite, is refused.
expect_exit(0 merge rel1.json abs2.json rel3.json abs4.json --json ${work}/all.json)
file(READ ${work}/all.json merged)
string(JSON shard GET "${merged}" suite shard)
if(NOT shard STREQUAL "1/1")
  message(FATAL_ERROR "the merged report is shard ${shard}, not 1/1")
endif()
expect_exit(2 merge rel1.json rel2.json rel3.json)
expect_match("${STDERR}" "shard 4/4 of the suite is missing: the merged report would lack its files")
expect_exit(2 merge rel1.json abs1.json rel2.json rel3.json rel4.json)
expect_match("${STDERR}" "shard 1/4 is given twice")
execute_process(COMMAND ${CRAZYSIM} check a/builds/x1/suite/one.scn --shard 2/4 --quiet
                        --json ${work}/other.json
                WORKING_DIRECTORY ${work} OUTPUT_QUIET ERROR_QUIET)
expect_exit(2 merge rel1.json other.json rel3.json rel4.json)
expect_match("${STDERR}" "are shards of different suites")
