# crazysim run FILE --plot SIGNAL,... --svg OUT.svg: chosen signals over time, one line per
# drone and signal, as a standalone SVG; telemetry columns and firmware log variables by
# name; an unknown signal is an error naming the closest, and --plot and --svg go together.
set(dir ${OUT_DIR}/run_plot)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/two.scn [=[
scenario "two drones"
duration 4 s
fleet cf = line(count: 2, spacing: 1 m)
at 0.5 s: cf.takeoff(height: 0.6 m, duration: 1.5 s)
expect up: eventually altitude(cf) >= 0.5 m by 3.5 s
]=])
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --plot z_m,ctrltarget.z --svg ${dir}/z.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "plot: [^\n]*z.svg \\(2 signals of 2 drones at 100 Hz\\)")
  message(FATAL_ERROR "crazysim run --plot: exit ${rc}\n${out}\n${err}")
endif()
file(READ ${dir}/z.svg svg)
foreach(want "<?xml version=\"1.0\"" "<svg xmlns=\"http://www.w3.org/2000/svg\""
        "aria-label=\"two drones\"" ">cf1 z_m<" ">cf2 z_m<" ">cf1 ctrltarget.z<"
        ">cf2 ctrltarget.z<" ">time (s)<")
  string(FIND "${svg}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "z.svg has no ${want}:\n${svg}")
  endif()
endforeach()
string(REGEX MATCHALL "<polyline" lines "${svg}")
list(LENGTH lines n)
if(n LESS 4)
  message(FATAL_ERROR "z.svg: ${n} lines for 2 signals of 2 drones")
endif()
# The same flight twice: the same bytes.
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --plot z_m,ctrltarget.z --svg ${dir}/z2.svg
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
file(READ ${dir}/z2.svg svg2)
if(NOT svg STREQUAL svg2)
  message(FATAL_ERROR "two runs of one scenario drew different plots")
endif()
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --plot z_mm --svg ${dir}/u.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--plot 'z_mm' is neither a telemetry column .* \\(the closest is z_m\\)")
  message(FATAL_ERROR "unknown signal: exit ${rc}\n${err}")
endif()
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --plot z_m
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--plot needs --svg FILE")
  message(FATAL_ERROR "--plot without --svg: exit ${rc}\n${err}")
endif()
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --svg ${dir}/u.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--svg needs --plot")
  message(FATAL_ERROR "--svg without --plot: exit ${rc}\n${err}")
endif()
message(STATUS "run --plot: ok")
