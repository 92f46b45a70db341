# Statistical expectations over a seed sweep (`in P % of seeds`): judged over all the seeds
# of each group (the other swept parameters), shown in the terminal, JSON, JUnit and HTML;
# the same bytes whatever -j; sharded runs keep a group on one shard and `crazysim merge`
# gives the unsharded report. Run by CTest with -DCRAZYSIM, -DSRC, -DOUT_DIR.
set(dir ${OUT_DIR}/seed_statistics)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(COPY ${SRC}/tests/cli/data/seed_statistics.scn DESTINATION ${dir})

function(expect_in text part)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${part}' in:\n${text}")
  endif()
endfunction()
function(strip_timing json_text out_var)
  string(JSON n LENGTH "${json_text}" scenarios)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON json_text REMOVE "${json_text}" scenarios ${i} timing)
  endforeach()
  set(${out_var} "${json_text}" PARENT_SCOPE)
endfunction()

execute_process(COMMAND ${CRAZYSIM} check seed_statistics.scn -j 1 --json j1.json
                        --junit j1.xml --report r.html
                WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)  # every run passes; `tight` fails over the seeds of gust=1.5m/s
  message(FATAL_ERROR "check: exit ${rc}, expected 1\n${out}${err}")
endif()
expect_in("${out}" "seed_statistics.scn [gust=1.5m/s,seed=3]: PASS")
expect_in("${out}" "seed_statistics.scn [gust=1.5m/s]:11: PASS over seeds  loose: max speed(cf1) <= 0.35 m/s during 3 s .. 5 s in 50 % of seeds\n  6 of 10 seeds satisfy it (5 needed, in 50 % of seeds)")
expect_in("${out}" "seed_statistics.scn [gust=1.5m/s]:12: FAIL over seeds  tight: max speed(cf1) <= 0.35 m/s during 3 s .. 5 s in 95 % of seeds\n  6 of 10 seeds satisfy it (10 needed, in 95 % of seeds)")
expect_in("${out}" "seed_statistics.scn [gust=0.5m/s]:12: PASS over seeds  tight")
expect_in("${out}" "  unsatisfied seeds: 2 (margin ")
expect_in("${out}" "20 runs: 20 pass, 0 fail, 0 error; 4 over seeds: 3 pass, 1 fail;")
expect_in("${out}" "-> FAIL")

file(READ ${dir}/j1.json j1)
string(JSON n LENGTH "${j1}" statistics)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "expected 4 statistics, got ${n}")
endif()
set(got "")
foreach(i 0 1 2 3)
  foreach(key group name verdict satisfied seeds)
    string(JSON v GET "${j1}" statistics ${i} ${key})
    string(APPEND got "${v} ")
  endforeach()
  string(JSON k LENGTH "${j1}" statistics ${i} outcomes)
  string(APPEND got "${k};")
endforeach()
set(want "gust=0.5m/s loose pass 10 10 10;gust=0.5m/s tight pass 10 10 10;gust=1.5m/s loose pass 6 10 10;gust=1.5m/s tight fail 6 10 10;")
if(NOT got STREQUAL want)
  message(FATAL_ERROR "statistics: ${got}\nexpected ${want}")
endif()

file(READ ${dir}/j1.xml xml)
expect_in("${xml}" "<testsuite name=\"seed_statistics.scn [gust=1.5m/s] (over seeds)\" tests=\"2\" failures=\"1\"")
expect_in("${xml}" "<testcase classname=\"seed_statistics[gust=1.5m/s]\" name=\"tight\"")
expect_in("${xml}" "<failure message=\"6 of 10 seeds satisfy it (10 needed, in 95 % of seeds); worst margin")
file(READ ${dir}/r.html html)
expect_in("${html}" "<h2 id=\"seed-statistics\">Seed statistics</h2>")
expect_in("${html}" "4 statistical expectations over seed sweeps: 3 hold, 1 fail.")

# The same report whatever -j (timing aside).
execute_process(COMMAND ${CRAZYSIM} check seed_statistics.scn -j 2 -q --json j2.json
                WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(READ ${dir}/j2.json j2)
strip_timing("${j1}" a)
strip_timing("${j2}" b)
if(NOT rc EQUAL 1 OR NOT a STREQUAL b)
  message(FATAL_ERROR "-j 2 changed the report (exit ${rc})")
endif()

# Shards keep a seed group on one shard: each shard judges its groups over all their seeds,
# and merging the shards gives the unsharded report.
set(shards "")
set(runs_seen 0)
foreach(k 1 2 3)
  execute_process(COMMAND ${CRAZYSIM} check seed_statistics.scn --shard ${k}/3 -q
                          --json s${k}.json
                  WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  file(READ ${dir}/s${k}.json s)
  string(JSON n LENGTH "${s}" scenarios)
  if(NOT n EQUAL 0 AND NOT n EQUAL 10 AND NOT n EQUAL 20)
    message(FATAL_ERROR "shard ${k}/3 holds ${n} runs: a seed group was split")
  endif()
  math(EXPR runs_seen "${runs_seen} + ${n}")
  list(APPEND shards ${dir}/s${k}.json)
endforeach()
if(NOT runs_seen EQUAL 20)
  message(FATAL_ERROR "the shards hold ${runs_seen} runs, not 20")
endif()
execute_process(COMMAND ${CRAZYSIM} merge ${shards} --json ${dir}/merged.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "merge: exit ${rc}, expected 1\n${out}${err}")
endif()
expect_in("${out}" "20 runs: 20 pass, 0 fail, 0 error; 4 over seeds: 3 pass, 1 fail")
file(READ ${dir}/merged.json merged)
strip_timing("${merged}" m)
if(NOT a STREQUAL m)
  file(WRITE ${dir}/a.notiming.json "${a}")
  file(WRITE ${dir}/merged.notiming.json "${m}")
  message(FATAL_ERROR "merged shards differ from one run: compare ${dir}/a.notiming.json and "
                      "${dir}/merged.notiming.json")
endif()
message(STATUS "seed_statistics: ok")
