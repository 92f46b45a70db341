# crazysim run FILE --csv: telemetry at the chosen rate, true state plus firmware log
# variables by their real names; an unknown variable is an error.
set(dir ${OUT_DIR}/run_csv)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/two.scn [=[
scenario "two drones"
duration 4 s
fleet cf = line(count: 2, spacing: 1 m)
at 0.5 s: cf.takeoff(height: 0.6 m, duration: 1.5 s)
expect up: eventually altitude(cf) >= 0.5 m by 3.5 s
]=])
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --csv ${dir}/t.csv --rate 50
                        --radio-csv ${dir}/radio.csv
                        --log stateEstimate.z,ctrltarget.z
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "crazysim run: exit ${rc}\n${out}\n${err}")
endif()
file(STRINGS ${dir}/t.csv lines)
list(LENGTH lines n)
# header + 2 drones x (4 s x 50 Hz + the sample at 0)
if(NOT n EQUAL 403)
  message(FATAL_ERROR "expected 403 lines, got ${n}")
endif()
list(GET lines 0 header)
if(NOT header STREQUAL "time_s,drone,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qx,qy,qz,qw,roll_deg,pitch_deg,yaw_deg,battery_v,on_ground,crashed,stateEstimate.z,ctrltarget.z")
  message(FATAL_ERROR "header: ${header}")
endif()
list(GET lines -1 last)
string(REPLACE "," ";" cells "${last}")
list(GET cells 0 t)
list(GET cells 1 drone)
list(GET cells 4 z)
list(GET cells 18 est_z)
if(NOT t STREQUAL "4.000" OR NOT drone STREQUAL "cf2")
  message(FATAL_ERROR "last row: ${last}")
endif()
if(z LESS 0.5 OR z GREATER 0.7 OR est_z LESS 0.5 OR est_z GREATER 0.7)
  message(FATAL_ERROR "after takeoff z = ${z}, stateEstimate.z = ${est_z}: ${last}")
endif()
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --csv ${dir}/u.csv --log no.such_var
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "'no.such_var' is not a firmware log variable")
  message(FATAL_ERROR "unknown log variable: exit ${rc}\n${err}")
endif()
# A typo gets the closest real name.
execute_process(COMMAND ${CRAZYSIM} run ${dir}/two.scn --csv ${dir}/u.csv --log pm.vbatt
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "'pm.vbatt' is not a firmware log variable \\(the closest is pm.vbat;")
  message(FATAL_ERROR "log variable typo: exit ${rc}\n${err}")
endif()
message(STATUS "run --csv: ok")
# --radio-csv: the radio's counters, one row per drone and direction; motion capture
# reaches both drones (one packed broadcast a frame, 100 Hz for 4 s) over an ideal link.
file(STRINGS ${dir}/radio.csv radio)
list(LENGTH radio n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "radio.csv: expected 5 lines, got ${n}")
endif()
list(GET radio 0 header)
if(NOT header STREQUAL "drone,radio,direction,sent,delivered,retried,lost,latency_p50_ms,latency_p99_ms,latency_max_ms")
  message(FATAL_ERROR "radio.csv header: ${header}")
endif()
list(GET radio 1 up)
if(NOT up MATCHES "^cf1,0,uplink,40[0-9],40[0-9],0,0,0,0,0$")
  message(FATAL_ERROR "radio.csv uplink of cf1: ${up}")
endif()
list(GET radio 4 down)
if(NOT down MATCHES "^cf2,0,downlink,")
  message(FATAL_ERROR "radio.csv last row: ${down}")
endif()
