# An empty verdict is not a pass: a file without expectations is "empty" and `check` exits 5
# (pytest's "no tests ran") unless --allow-empty; the run line, the summary, JSON and JUnit
# say so; in a suite, 2 (errors) > 1 (a failure) > 5 (empty) > 0, and the empty runs are
# listed; `merge` gives the same code. Run by CTest with -DCRAZYSIM, -DSRC, -DOUT_DIR.
function(expect_exit code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(STDOUT "${out}" PARENT_SCOPE)
endfunction()

function(expect_match text pattern)
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "no match for '${pattern}' in:\n${text}")
  endif()
endfunction()

set(dir ${OUT_DIR}/check_empty)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(head "duration 2 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 1 s)\n")
file(WRITE ${dir}/empty.scn "scenario \"nothing expected\"\n${head}")
file(WRITE ${dir}/pass.scn "scenario \"holds\"\n${head}expect altitude(cf1) <= 1 m\n")
file(WRITE ${dir}/fail.scn "scenario \"breaks\"\n${head}expect altitude(cf1) <= 0.2 m\n")
file(WRITE ${dir}/error.scn "scenario \"broken\"\nduration 2 m\n")

# One file.
expect_exit(5 check ${dir}/empty.scn --json ${dir}/empty.json --junit ${dir}/empty.xml)
expect_match("${STDOUT}" "empty.scn: EMPTY \\(no expectations, 2.0 s simulated")
expect_match("${STDOUT}" "1 run judged nothing \\(no expectation, or none judged; exit 5 unless --allow-empty\\): [^\n]*empty.scn\n")
expect_match("${STDOUT}" "1 run: 0 pass, 0 fail, 0 error, 1 empty; .* -> EMPTY\n")
file(READ ${dir}/empty.json json)
string(JSON verdict GET "${json}" scenarios 0 verdict)
if(NOT verdict STREQUAL "empty")
  message(FATAL_ERROR "JSON verdict ${verdict}:\n${json}")
endif()
file(READ ${dir}/empty.xml xml)
expect_match("${xml}" "<testsuites name=\"crazysim\" tests=\"1\" failures=\"0\" errors=\"0\"")
expect_match("${xml}" "<testsuite [^\n]* tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"1\"")
expect_match("${xml}" "name=\"\\(run\\)\"[^\n]*>\n      <skipped message=\"no expectations: nothing was judged\" />")
expect_match("${xml}" "<property name=\"verdict\" value=\"empty\" />")

expect_exit(0 check ${dir}/empty.scn --allow-empty)
expect_match("${STDOUT}" "allowed by --allow-empty")
expect_match("${STDOUT}" "-> PASS\n")

# Suites: the precedence of the exit codes, and the empty runs listed.
expect_exit(5 check ${dir}/pass.scn ${dir}/empty.scn -j 2 --quiet)
expect_match("${STDOUT}" "empty.scn: EMPTY")  # --quiet keeps it: it is not a pass
expect_match("${STDOUT}" "2 runs: 1 pass, 0 fail, 0 error, 1 empty; .* -> EMPTY\n")
expect_exit(1 check ${dir}/fail.scn ${dir}/empty.scn -j 2)
expect_match("${STDOUT}" "1 run judged nothing \\(no expectation, or none judged; not a pass; the errors or failures decide the exit code\\)")
expect_match("${STDOUT}" "-> FAIL\n")
expect_exit(2 check ${dir}/fail.scn ${dir}/empty.scn ${dir}/error.scn -j 2)
expect_exit(0 check ${dir}/pass.scn ${dir}/empty.scn -j 2 --allow-empty)

# Shards merged: the same verdicts and exit codes.
expect_exit(5 check ${dir}/pass.scn ${dir}/empty.scn --shard 1/1 --json ${dir}/shard.json)
expect_exit(5 merge ${dir}/shard.json --json ${dir}/merged.json)
expect_match("${STDOUT}" "1 run judged nothing")
expect_match("${STDOUT}" "merged 1 report: 2 runs: 1 pass, 0 fail, 0 error, 1 empty")
expect_exit(0 merge ${dir}/shard.json --allow-empty)
file(READ ${dir}/shard.json a)
file(READ ${dir}/merged.json b)
string(JSON a REMOVE "${a}" scenarios 0 timing)
string(JSON a REMOVE "${a}" scenarios 1 timing)
string(JSON b REMOVE "${b}" scenarios 0 timing)
string(JSON b REMOVE "${b}" scenarios 1 timing)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "merge changed the report:\n${a}\n---\n${b}")
endif()
message(STATUS "empty verdicts: exit 5, --allow-empty, suites and merge as documented")
