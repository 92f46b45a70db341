# The JUnit report of a suite with a pass, a failure, an error, an expected failure and an
# empty run is valid against Jenkins' xunit schema (tests/cli/data/jenkins-junit.xsd, by
# xmllint) and reads in GitLab's way (tests/cli/scripts/gitlab_junit.py): one testcase per
# status, real times, no file/line attributes on testcases, xfail and empty as <skipped>.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
find_program(XMLLINT xmllint REQUIRED)
find_program(PYTHON3 python3 REQUIRED)
set(xsd ${SRC}/tests/cli/data/jenkins-junit.xsd)
set(dir ${OUT_DIR}/junit_schema)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir}/suite)
set(head "duration 2 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 1 s)\n")
file(WRITE ${dir}/suite/pass.scn "scenario \"holds\"\n${head}expect altitude(cf1) <= 1 m\n")
file(WRITE ${dir}/suite/fail.scn "scenario \"breaks\"\n${head}expect altitude(cf1) <= 0.2 m\n")
file(WRITE ${dir}/suite/xfail.scn
     "scenario \"breaks as declared\"\n${head}expect altitude(cf1) <= 0.2 m fails\n")
file(WRITE ${dir}/suite/empty.scn "scenario \"nothing expected\"\n${head}")
file(WRITE ${dir}/suite/error.scn "scenario \"broken\"\nduration 2 m\n")

execute_process(COMMAND ${CRAZYSIM} check ${dir}/suite -j 2 --junit ${dir}/all.xml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 2 OR NOT EXISTS ${dir}/all.xml)
  message(FATAL_ERROR "check: exit ${rc}, expected 2 (a run has errors)\n${out}${err}")
endif()

function(validate file expect_valid)
  execute_process(COMMAND ${XMLLINT} --noout --schema ${xsd} ${file}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_valid AND NOT rc EQUAL 0)
    file(READ ${file} xml)
    message(FATAL_ERROR "Jenkins' xunit schema rejects ${file}:\n${err}\n${xml}")
  elseif(NOT expect_valid AND rc EQUAL 0)
    message(FATAL_ERROR "the schema accepts ${file}, which Jenkins rejects")
  endif()
endfunction()
validate(${dir}/all.xml TRUE)

# The schema is no rubber stamp: a testcase's file/line (what the report wrote before) and a
# skipped count on <testsuites> are refused.
file(WRITE ${dir}/with_file.xml "<testsuites><testsuite name=\"s\" tests=\"1\" failures=\"0\" errors=\"0\"><testcase classname=\"c\" name=\"n\" file=\"a.scn\" line=\"3\" time=\"0.1\"/></testsuite></testsuites>\n")
validate(${dir}/with_file.xml FALSE)
file(WRITE ${dir}/with_skipped.xml "<testsuites skipped=\"1\"><testsuite name=\"s\" tests=\"1\" failures=\"0\" errors=\"0\"><testcase name=\"n\"><skipped/></testcase></testsuite></testsuites>\n")
validate(${dir}/with_skipped.xml FALSE)

# GitLab's reading: a status per testcase, times above 0 where a run flew (4 of the 5 runs;
# the error never flew).
execute_process(COMMAND ${PYTHON3} ${SRC}/tests/cli/scripts/gitlab_junit.py ${dir}/all.xml
                RESULT_VARIABLE rc OUTPUT_VARIABLE gitlab ERROR_VARIABLE err)
string(STRIP "${gitlab}" gitlab)
if(NOT rc EQUAL 0 OR NOT gitlab STREQUAL "success 1 failed 1 error 1 skipped 2 timed 4")
  message(FATAL_ERROR "GitLab would read: ${gitlab} (exit ${rc}) ${err}")
endif()

file(READ ${dir}/all.xml xml)
foreach(part "<skipped message=\"xfail: fails as declared; margin -"
             "<skipped message=\"no expectations: nothing was judged\""
             "<property name=\"line line5\" value=\"${dir}/suite/pass.scn:5\""
             "<error message=")
  string(FIND "${xml}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the JUnit report lacks ${part}\n${xml}")
  endif()
endforeach()
if(xml MATCHES "<testcase [^>]*(file|line)=")
  message(FATAL_ERROR "a testcase has a file or line attribute:\n${xml}")
endif()
message(STATUS "JUnit: valid against Jenkins' xunit schema, read as GitLab reads it")
