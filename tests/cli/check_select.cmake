# Choosing runs: --list prints the runs a command would fly (file [variant] seed N) and
# flies nothing; -k EXPR keeps the runs pytest's -k would (words in the file, variant or
# title; not, and, or, parentheses); --last-failed REPORT flies again only what the report
# did not pass, refuses a report naming runs the inputs lack, and the reports record the
# selection, which merge wants equal in every shard.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
set(dir ${OUT_DIR}/check_select)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir}/suite)
set(head "duration 2 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 1 s)\n")
file(WRITE ${dir}/suite/pass.scn "scenario \"holds\"\nseed 4\n${head}expect altitude(cf1) <= 1 m\n")
file(WRITE ${dir}/suite/sweep.scn "scenario \"a ceiling sweep\"\nseed 5\nsweep top in [0.2 m, 1 m]\n"
     "${head}expect altitude(cf1) <= top\n")
file(WRITE ${dir}/suite/error.scn "scenario \"broken\"\nduration 2 m\n")

function(crazysim code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
  set(ERR "${err}" PARENT_SCOPE)
endfunction()
function(expect_equal actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    message(FATAL_ERROR "got:\n${actual}\nexpected:\n${expected}")
  endif()
endfunction()

# --list: every run, nothing flown (a file with errors is listed as such, exit 2).
crazysim(2 check suite --list --json ${dir}/never.json)
expect_equal("${OUT}" "suite/error.scn (has errors: not flown)\nsuite/pass.scn seed 4\nsuite/sweep.scn [top=0.2m] seed 5\nsuite/sweep.scn [top=1m] seed 5\n")
if(EXISTS ${dir}/never.json)
  message(FATAL_ERROR "--list wrote a report")
endif()
crazysim(0 check suite/pass.scn suite/sweep.scn --list --seed 9 --shard 1/1)
expect_equal("${OUT}" "suite/pass.scn seed 9\nsuite/sweep.scn [top=0.2m] seed 9\nsuite/sweep.scn [top=1m] seed 9\n")

# -k: pytest's words and operators, case-insensitive, over file, variant and title.
crazysim(0 check suite --list -k "sweep and not top=1m")
expect_equal("${OUT}" "suite/sweep.scn [top=0.2m] seed 5\n")
crazysim(0 check suite --list -k "HOLDS or (ceiling and 1m)")
expect_equal("${OUT}" "suite/pass.scn seed 4\nsuite/sweep.scn [top=1m] seed 5\n")
crazysim(2 check suite --list -k "pass and")
if(NOT ERR MATCHES "-k 'pass and': it ends after 'and'")
  message(FATAL_ERROR "-k error: ${ERR}")
endif()
# A -k that matches no run of the suite (on any shard) is pytest's "no tests ran": exit 5.
crazysim(5 check suite -k "nosuchword")
if(NOT ERR MATCHES "-k 'nosuchword' matches no run of the suite \\(exit 5 unless --allow-empty\\)")
  message(FATAL_ERROR "-k matching nothing: ${ERR}")
endif()
crazysim(0 check suite -k "nosuchword" --allow-empty)
crazysim(0 check suite -k "pass" --json ${dir}/k.json)
file(READ ${dir}/k.json json)
string(JSON selection GET "${json}" suite selection)
expect_equal("${selection}" "-k 'pass'")

# --last-failed: the failed run and the error, nothing else.
crazysim(2 check suite -j 2 --json ${dir}/first.json)
crazysim(2 check suite --list --last-failed ${dir}/first.json)  # 2: error.scn still has errors
expect_equal("${OUT}" "suite/error.scn (has errors: not flown)\nsuite/sweep.scn [top=0.2m] seed 5\n")
# The same files spelt another way (absolute paths) are the same runs.
crazysim(2 check ${dir}/suite/sweep.scn ${dir}/suite/error.scn --list --last-failed ${dir}/first.json)
expect_equal("${OUT}" "${dir}/suite/sweep.scn [top=0.2m] seed 5\n${dir}/suite/error.scn (has errors: not flown)\n")
crazysim(2 check ${dir}/suite/sweep.scn ${dir}/suite/error.scn --json ${dir}/again.json
         --last-failed ${dir}/first.json)
string(REGEX MATCH "[0-9]+ runs?: [^;]*" summary "${OUT}")
expect_equal("${summary}" "2 runs: 0 pass, 1 fail, 1 error")
# A failed run the inputs lack: an error, not a rerun that passes without it.
crazysim(2 check suite/pass.scn --last-failed ${dir}/first.json)
if(NOT ERR MATCHES "--last-failed [^:]*first.json: suite/sweep.scn \\[top=0.2m\\] is not among the inputs")
  message(FATAL_ERROR "--last-failed with a run missing: ${ERR}")
endif()
# A report where everything passed: nothing to fly again.
crazysim(0 check suite/pass.scn --json ${dir}/passed.json)
crazysim(0 check suite --last-failed ${dir}/passed.json)
if(NOT OUT MATCHES "every run passed, nothing to fly again" OR NOT OUT MATCHES "0 runs:")
  message(FATAL_ERROR "--last-failed of a passing report:\n${OUT}")
endif()
crazysim(2 check suite --last-failed ${dir}/missing.json)

# A statistical expectation that failed over its seeds: every seed of its group again.
file(COPY ${SRC}/tests/cli/data/seed_statistics.scn DESTINATION ${dir})
crazysim(1 check seed_statistics.scn -j 2 --json ${dir}/seeds.json)
crazysim(0 check seed_statistics.scn --list --last-failed ${dir}/seeds.json)
string(REGEX MATCHALL "\\[gust=1.5m/s,seed=[0-9]+\\]" again "${OUT}")
list(LENGTH again n)
if(NOT n EQUAL 10 OR OUT MATCHES "gust=0.5m/s")
  message(FATAL_ERROR "--last-failed of a failed seed group flies ${n} runs:\n${OUT}")
endif()

# merge: the shards must have chosen the same runs.
crazysim(0 check suite --shard 1/2 -k pass --json ${dir}/s1.json)
crazysim(1 check suite --shard 2/2 -k sweep --json ${dir}/s2.json)
crazysim(2 merge ${dir}/s1.json ${dir}/s2.json)
if(NOT ERR MATCHES "chose different runs of the suite \\(-k 'sweep' and -k 'pass'\\)")
  message(FATAL_ERROR "merge of different selections: ${ERR}")
endif()
message(STATUS "--list, -k and --last-failed choose the runs as documented")
