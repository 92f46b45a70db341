# Report destinations: checked before anything flies (a missing or unwritable folder, a
# folder given as the file: exit 2 at once, naming the option), and "-" for stdout: the
# report alone there (parseable), the human text on stderr; only one report on stdout.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
set(dir ${OUT_DIR}/report_paths)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(head "duration 2 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 1 s)\n")
file(WRITE ${dir}/pass.scn "scenario \"holds\"\n${head}expect altitude(cf1) <= 1 m\n")
# A suite that would take long: the refusal must come before it flies.
file(WRITE ${dir}/long.scn "scenario \"long\"\nduration 600 s\ndrone cf1 at (0, 0, 0) m\n"
     "expect altitude(cf1) <= 1 m\n")

function(expect_refusal pattern)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 20)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${pattern}" OR out MATCHES "runs?:")
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected 2 before flying, with "
                        "'${pattern}'\n${out}${err}")
  endif()
endfunction()
expect_refusal("--json ${dir}/missing/all.json: the folder '${dir}/missing' does not exist"
               check ${dir}/long.scn --json ${dir}/missing/all.json)
expect_refusal("--junit ${dir}: is a folder, not a file" check ${dir}/long.scn --junit ${dir})
expect_refusal("--junit -: --json already writes to the standard output"
               check ${dir}/long.scn --json - --junit -)
expect_refusal("--report ${dir}/no/r.html: the folder" check ${dir}/long.scn --report ${dir}/no/r.html)
expect_refusal("--json ${dir}/nowhere/m.json: the folder" merge ${dir}/x.json --json ${dir}/nowhere/m.json)

# --json -: stdout is the report, nothing else; the summary is on stderr.
execute_process(COMMAND ${CRAZYSIM} check ${dir}/pass.scn --json - --junit ${dir}/p.xml
                RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT err MATCHES "1 run: 1 pass, 0 fail, 0 error; .* -> PASS\n")
  message(FATAL_ERROR "check --json -: exit ${rc}\n${json}\n${err}")
endif()
string(JSON verdict ERROR_VARIABLE bad GET "${json}" scenarios 0 verdict)
if(bad OR NOT verdict STREQUAL "pass" OR NOT EXISTS ${dir}/p.xml OR EXISTS ${dir}/-)
  message(FATAL_ERROR "check --json -: stdout is not the report (${bad}):\n${json}")
endif()
file(WRITE ${dir}/from_stdout.json "${json}")

# --junit -: the XML alone on stdout.
execute_process(COMMAND ${CRAZYSIM} check ${dir}/pass.scn --junit -
                RESULT_VARIABLE rc OUTPUT_VARIABLE xml ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT xml MATCHES "^<\\?xml version=\"1.0\" encoding=\"UTF-8\"\\?>\n<testsuites"
   OR NOT xml MATCHES "</testsuites>\n$" OR NOT err MATCHES "-> PASS")
  message(FATAL_ERROR "check --junit -: exit ${rc}\n${xml}\n${err}")
endif()

# merge --json - too.
execute_process(COMMAND ${CRAZYSIM} merge ${dir}/from_stdout.json --json -
                RESULT_VARIABLE rc OUTPUT_VARIABLE merged ERROR_VARIABLE err)
string(JSON verdict ERROR_VARIABLE bad GET "${merged}" scenarios 0 verdict)
if(NOT rc EQUAL 0 OR bad OR NOT err MATCHES "merged 1 report: 1 run: 1 pass")
  message(FATAL_ERROR "merge --json -: exit ${rc}\n${merged}\n${err}")
endif()
message(STATUS "report paths checked before the suite, '-' is stdout")
