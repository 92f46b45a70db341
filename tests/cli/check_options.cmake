# crazysim check's options: globs, --variant, --seed, --timeout, --artifacts, --shard
# errors, --quiet, -v, exit codes (2 errors > 1 fail > 0), no colour and no progress bar
# when the output is not a terminal. Run by CTest with -DCRAZYSIM, -DSRC, -DOUT_DIR.
set(dir ${OUT_DIR}/check_options)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

function(crazysim code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} WORKING_DIRECTORY ${dir}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
  endif()
  set(OUT_TEXT "${out}" PARENT_SCOPE)
  set(ERR_TEXT "${err}" PARENT_SCOPE)
endfunction()
function(expect_in text part)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${part}' in:\n${text}")
  endif()
endfunction()
function(expect_not_in text part)
  string(FIND "${text}" "${part}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "did not expect '${part}' in:\n${text}")
  endif()
endfunction()

file(WRITE ${dir}/s/ok.scn [=[
scenario "hover"
duration 5 s
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: 0.5 m, duration: 1.5 s)
expect up: eventually altitude(cf1) >= 0.4 m by 4 s
]=])
file(WRITE ${dir}/s/sweep.scn [=[
scenario "sweep"
duration 3 s
sweep h in [0.3 m, 0.6 m]
drone cf1 at (0, 0, 0) m
at 0.5 s: cf1.takeoff(height: h, duration: 1.5 s)
expect low: altitude(cf1) <= 0.45 m
]=])
file(WRITE ${dir}/s/deep/broken.scn "scenario \"broken\"\nduration 3 parsecs\n")
file(WRITE ${dir}/s/_lib.scn "let x = 1 m\n")

# A sweep: one variant passes, the other fails -> exit 1, the failing line shown.
crazysim(1 check s/sweep.scn)
expect_in("${OUT_TEXT}" "s/sweep.scn [h=0.3m]: PASS")
expect_in("${OUT_TEXT}" "s/sweep.scn [h=0.6m]: FAIL")
expect_in("${OUT_TEXT}" "  s/sweep.scn:6: fail  low: altitude(cf1) <= 0.45 m  margin -")
string(ASCII 27 esc)
expect_not_in("${OUT_TEXT}" "${esc}[")  # not a terminal: no colour
expect_not_in("${ERR_TEXT}" "\r")      # ... and no progress bar

# A misspelt subcommand is named, with the closest one.
crazysim(2 chek s/ok.scn)
expect_in("${ERR_TEXT}" "crazysim: unknown subcommand 'chek' (the closest is 'check')")
expect_in("${ERR_TEXT}" "subcommands: check, run, firmware, bench, serve, merge, app")
crazysim(0 help)
expect_in("${OUT_TEXT}" "Subcommands:")

# --variant picks one run; an unknown variant is an error.
crazysim(0 check s/sweep.scn --variant h=0.3m)
expect_not_in("${OUT_TEXT}" "h=0.6m")
crazysim(2 check s/sweep.scn --variant h=9m)
expect_in("${ERR_TEXT}" "no run has the variant 'h=9m'")
expect_in("${OUT_TEXT}" "errors above; ")
expect_not_in("${OUT_TEXT}" "-> PASS")

# A directory: every .scn below, "_" files left out; the broken one makes it exit 2.
crazysim(2 check s --json all.json)
expect_in("${ERR_TEXT}" "broken.scn:2:")
expect_in("${OUT_TEXT}" "s/deep/broken.scn: ERROR")
expect_not_in("${OUT_TEXT}" "_lib.scn")
file(READ ${dir}/all.json j)
string(JSON n LENGTH "${j}" scenarios)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "4 runs expected in the JSON, got ${n}")
endif()
string(JSON first GET "${j}" scenarios 0 file)
string(JSON v GET "${j}" scenarios 0 verdict)
if(NOT first STREQUAL "s/deep/broken.scn" OR NOT v STREQUAL "error")
  message(FATAL_ERROR "first run ${first} ${v}")
endif()

# Globs, quiet and verbose.
crazysim(1 check "s/*.scn" --quiet)
expect_not_in("${OUT_TEXT}" "ok.scn")
expect_in("${OUT_TEXT}" "[h=0.6m]: FAIL")
expect_in("${OUT_TEXT}" "3 runs: 2 pass, 1 fail, 0 error")
crazysim(0 check s/ok.scn -v)
expect_in("${OUT_TEXT}" "  s/ok.scn:5: pass  up: eventually altitude(cf1) >= 0.4 m by 4 s  margin +")
crazysim(2 check "s/nothing*.scn")
expect_in("${ERR_TEXT}" "nothing matches 's/nothing*.scn'")
expect_in("${OUT_TEXT}" "-> ERROR")
file(MAKE_DIRECTORY ${dir}/empty)
crazysim(2 check empty)
expect_in("${ERR_TEXT}" "no .scn files below 'empty'")
expect_in("${OUT_TEXT}" "0 runs: 0 pass, 0 fail, 0 error; errors above; ")
expect_in("${OUT_TEXT}" "-> ERROR")

# --seed goes into the report; the same seed gives the same bytes.
crazysim(0 check s/ok.scn --seed 42 --json a.json)
crazysim(0 check s/ok.scn --seed 42 --json b.json -j 2)
file(READ ${dir}/a.json a)
file(READ ${dir}/b.json b)
string(JSON seed GET "${a}" scenarios 0 seed)
if(NOT seed EQUAL 42)
  message(FATAL_ERROR "--seed 42 gave seed ${seed}")
endif()
string(JSON a REMOVE "${a}" scenarios 0 timing)
string(JSON b REMOVE "${b}" scenarios 0 timing)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "same seed, different reports:\n${a}\n${b}")
endif()

# --artifacts keeps CSV and HTML of the failing run only.
crazysim(1 check s/sweep.scn --artifacts art)
file(GLOB kept RELATIVE ${dir}/art ${dir}/art/*)
list(SORT kept)
if(NOT kept STREQUAL "s_sweep__h=0.6m.csv;s_sweep__h=0.6m.html")
  message(FATAL_ERROR "artifacts: ${kept}")
endif()
file(STRINGS ${dir}/art/s_sweep__h=0.6m.csv header LIMIT_COUNT 1)
if(NOT header MATCHES "^time_s,drone,x_m,y_m,z_m")
  message(FATAL_ERROR "telemetry CSV header: ${header}")
endif()

# --timeout: a run past its wall-time bound is an error, not a hang.
file(WRITE ${dir}/long.scn [=[
scenario "long"
duration 600 s
fleet cf = grid(rows: 4, cols: 4, spacing: 0.5 m)
]=])
crazysim(2 check long.scn --timeout 0.3)
expect_in("${OUT_TEXT}" "long.scn: ERROR")

# Bad shard specifications.
crazysim(2 check s/ok.scn --shard 4/3)
expect_in("${ERR_TEXT}" "--shard wants K/N")
crazysim(0 check s/ok.scn --shard 1/1)
message(STATUS "check options: ok")
