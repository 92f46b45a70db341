# crazysim fmt (runtime/cli/fmt_command.cpp): rewrites a file in the canonical layout and
# names it; a second run changes nothing; --check changes nothing and exits 1 on a file that
# is not formatted; a file that does not parse gets its located diagnostic, exit 2, and is
# left byte for byte as it was. Formatted scenarios fly to the same JSON report, byte for
# byte but the input hashes and the wall times. The repository's own scenarios are formatted
# (fmt --check passes on them); the front end's fixtures (tests/dsl/golden, hostile) are not
# checked: their expected diagnostics quote their columns.
function(expect_exit code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120 WORKING_DIRECTORY ${WORKDIR})
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(STDOUT "${out}" PARENT_SCOPE)
  set(STDERR "${err}" PARENT_SCOPE)
endfunction()

set(dir ${OUT_DIR}/fmt)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir}/tree/sub)
set(WORKDIR ${dir})

file(WRITE ${dir}/tree/ugly.scn "scenario \"ugly\"\nduration 5s\ndrone cf1 at(0,0,0)m{\n   controller mellinger   # inner\n}\nat 1 s:cf1.takeoff(height:1 m,duration: 2 s)\n\n\n")
set(pretty "scenario \"ugly\"\nduration 5 s\ndrone cf1 at (0, 0, 0) m {\n  controller mellinger  # inner\n}\nat 1 s: cf1.takeoff(height: 1 m, duration: 2 s)\n")
file(WRITE ${dir}/tree/sub/fine.scn "${pretty}")

expect_exit(1 fmt --check tree)
if(NOT STDOUT MATCHES "tree/ugly.scn: not formatted" OR STDOUT MATCHES "fine.scn")
  message(FATAL_ERROR "fmt --check printed:\n${STDOUT}")
endif()
if(NOT STDERR MATCHES "1 of 2 files not formatted")
  message(FATAL_ERROR "fmt --check said:\n${STDERR}")
endif()
file(READ ${dir}/tree/ugly.scn after_check)
if(NOT after_check MATCHES "at\\(0,0,0\\)m")
  message(FATAL_ERROR "fmt --check changed the file:\n${after_check}")
endif()

expect_exit(0 fmt tree)
if(NOT STDOUT STREQUAL "tree/ugly.scn: formatted\n")
  message(FATAL_ERROR "fmt printed:\n${STDOUT}")
endif()
file(READ ${dir}/tree/ugly.scn got)
if(NOT got STREQUAL pretty)
  message(FATAL_ERROR "fmt wrote:\n${got}\nexpected:\n${pretty}")
endif()
expect_exit(0 fmt tree/ugly.scn)
if(NOT STDOUT STREQUAL "")
  message(FATAL_ERROR "a second fmt changed something:\n${STDOUT}")
endif()
expect_exit(0 fmt --check tree)

# A file that does not parse: the diagnostic, exit 2, the bytes untouched.
set(broken "drone cf1 at (0, 0, 0) m\nat 1 s:   cf1.takeoff(height: 1 m\nexpect   altitude(cf1) <= 2 m\n")
file(WRITE ${dir}/broken.scn "${broken}")
expect_exit(2 fmt broken.scn)
if(NOT STDERR MATCHES "broken.scn:3:1: error: expected `\\)` to close the `\\(` on line 2"
   OR NOT STDERR MATCHES "help: ")
  message(FATAL_ERROR "no located diagnostic:\n${STDERR}")
endif()
file(READ ${dir}/broken.scn after)
if(NOT after STREQUAL broken)
  message(FATAL_ERROR "fmt changed a file that does not parse:\n${after}")
endif()
expect_exit(2 fmt --check broken.scn)
expect_exit(2 fmt ${SRC}/tests/dsl/hostile/nul.scn)
if(NOT STDERR MATCHES "nul.scn:[0-9]+:[0-9]+: error: NUL byte")
  message(FATAL_ERROR "no located diagnostic for NUL:\n${STDERR}")
endif()
expect_exit(2 fmt no_such_file.scn)

# Formatted scenarios fly the same: the same JSON report but for the hashes of the inputs
# and the wall times. These files are ones the layout changes (or changed before the
# repository was formatted: then the copies are unformatted first, by hand, below).
file(MAKE_DIRECTORY ${dir}/before ${dir}/after)
set(flights scenarios/show.scn tutorials/lab6-show-safety/show.scn
    tutorials/lab3-state-estimation/estimate.scn tutorials/lab4-trajectories/solution/circle.scn)
foreach(f IN LISTS flights)
  get_filename_component(name ${f} NAME)
  file(READ ${SRC}/${f} text)
  # Unformat: squeeze the spaces after commas and colons, indent with a tab, pad comments
  # (not in the title, a string).
  string(REGEX MATCH "scenario \"[^\"]*\"" title "${text}")
  string(REPLACE "${title}" "@TITLE@" text "${text}")
  string(REPLACE ", " "," text "${text}")
  string(REPLACE ": " ":" text "${text}")
  string(REPLACE "\n  " "\n\t " text "${text}")
  string(REPLACE "  #" "        #" text "${text}")
  string(REPLACE "@TITLE@" "${title}" text "${text}")
  file(WRITE ${dir}/before/${name} "${text}")
  file(WRITE ${dir}/after/${name} "${text}")
  set(WORKDIR ${dir}/after)
  expect_exit(0 fmt ${name})
  if(NOT STDOUT MATCHES "formatted")
    message(FATAL_ERROR "the unformatted ${name} was not changed by fmt:\n${text}")
  endif()
  foreach(side before after)
    set(WORKDIR ${dir}/${side})
    execute_process(COMMAND ${CRAZYSIM} check ${name} --json report.json
                    WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc_${side}
                    OUTPUT_QUIET ERROR_QUIET TIMEOUT 120)
    file(READ ${dir}/${side}/report.json json_${side})
    string(REGEX REPLACE "\"fnv1a64:[0-9a-f]+\"" "\"HASH\"" json_${side} "${json_${side}}")
    string(REGEX REPLACE "\"timing\": *{[^}]*}" "\"timing\": {}" json_${side} "${json_${side}}")
    # An expectation's text is the formula as written: its words, not its spaces.
    string(REGEX MATCHALL "\"text\": \"[^\"]*\"" texts_${side} "${json_${side}}")
    string(REPLACE " " "" texts_${side} "${texts_${side}}")
    string(REGEX REPLACE "\"text\": \"[^\"]*\"" "\"text\": TEXT" json_${side} "${json_${side}}")
  endforeach()
  if(NOT texts_before STREQUAL texts_after)
    message(FATAL_ERROR "${f}: formatted, its expectations read differently:\n${texts_before}\n${texts_after}")
  endif()
  if(NOT rc_before EQUAL rc_after OR NOT json_before STREQUAL json_after)
    message(FATAL_ERROR "${f}: formatted, it flies differently (exit ${rc_before} vs ${rc_after})\n"
                        "before:\n${json_before}\nafter:\n${json_after}")
  endif()
  string(LENGTH "${json_after}" n)
  if(n LESS 500)
    message(FATAL_ERROR "${f}: a report too short to compare:\n${json_after}")
  endif()
endforeach()

# The repository is formatted.
set(WORKDIR ${SRC})
expect_exit(0 fmt --check scenarios examples tutorials tests/cli/data)
