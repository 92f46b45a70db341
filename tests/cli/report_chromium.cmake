# The HTML report of real runs in headless Chromium: no script error, the replay works
# (its self-test), every plot drawn. Skipped, saying so, only when chromium is absent.
set(dir ${OUT_DIR}/report_chromium)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir}/profile)
find_program(CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT CHROMIUM)
  message(STATUS "SKIPPED: chromium is not installed (bash .ci/setup installs it)")
  return()
endif()
execute_process(COMMAND ${CRAZYSIM} check scenarios/unsafe scenarios/radio/lossy_link.scn
                        scenarios/trajectories/velocity_stream.scn -j 2 --quiet
                        --report ${dir}/report.html
                WORKING_DIRECTORY ${SRC} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check --report: exit ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${CHROMIUM} --headless=new --no-sandbox --disable-dev-shm-usage --disable-gpu
                        --disable-background-networking --disable-component-update --disable-sync
                        --disable-quic --no-first-run --user-data-dir=${dir}/profile
                        --dump-dom "file://${dir}/report.html#selftest"
                RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE log TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromium: exit ${rc}\n${log}")
endif()
string(REGEX MATCH "<pre id=\"script-errors\"[^>]*>([^<]*)</pre>" m "${dom}")
if(NOT m)
  message(FATAL_ERROR "no script-errors element in the DOM")
endif()
if(NOT "${CMAKE_MATCH_1}" STREQUAL "")
  message(FATAL_ERROR "script errors in the report:\n${CMAKE_MATCH_1}")
endif()
foreach(part "data-replays=\"3\"" "selftest ok: 3 replays" "Closest separation" "threshold 0.3 m"
             "Radio uplink latency" "Radio downlink latency" "p99 ms" "Margins over time" "Top view (x, y)" "Side view (x, z)")
  string(FIND "${dom}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the rendered report lacks '${part}'")
  endif()
endforeach()
message(STATUS "report in chromium: ok")
