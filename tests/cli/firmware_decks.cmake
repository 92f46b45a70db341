# Decks beneath a checkout (firmware/sdk/platform/src/fw_decks.c): the vendored release
# (../shared/vendor/crazyflie-firmware, or /work/shared/vendor/...) with a Flow deck v2, through
# `crazysim check`:
# - the one-wire scan finds the deck (deck.bcFlow2 = 1; 0 on a drone without it), the
#   release's own zranger2.c publishes the range (range.zrange follows the height) and its
#   flowdeck_v1v2.c the motion counts (motion.deltaX), and the drone flies a step on the
#   Kalman filter from the flow alone;
# - its breaking twin: the same flight with the flow switched off by the real driver's own
#   param (motion.disable = 1) drifts, and the verdict fails, naming cf1;
# - a configuration without the flow deck's driver (CONFIG_DECK_FLOW = n) is refused at the
#   `firmware` line;
# - `estimator ukf` on a configuration without CONFIG_ESTIMATOR_UKF_ENABLE (cf2_defconfig has
#   it off) is refused at the `firmware` line: the firmware would fly Kalman instead;
# - with it set, the release's own UKF flies: its covariance turns NaN at the first
#   measurement after its bias average (the re-implementation recomputes its sigma points
#   there, firmware/README.md "The UKF"), so the ToF is never fused and the hold fails,
#   naming cf1.
# Without the vendored release the test is skipped with a message.
include(${SRC}/tests/support/vendored_release.cmake)
require_vendored_release("the vendored crazyflie-firmware release (../shared/vendor) is absent")
set(dir ${OUT_DIR}/firmware_decks)
file(REMOVE_RECURSE ${dir})
set(ENV{CRAZYSIM_CACHE_DIR} ${dir}/cache)

function(check_file file expect_rc out_var)
  execute_process(COMMAND ${CRAZYSIM} check ${file} -v
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expect_rc})
    message(FATAL_ERROR "${file}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

function(write_flight file cf1_lines)
  file(WRITE ${file} "scenario \"a flow deck beneath the release\"
duration 13 s
seed 3
drone cf1 at (0, 0, 0) m {
  positioning flowdeck
  firmware \"${vendor}\"
${cf1_lines}}
drone cf2 at (1, 0, 0) m {
  positioning perfect
  firmware \"${vendor}\"
}
at 2 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
at 2 s: cf2.takeoff(height: 0.8 m, duration: 2 s)
at 6 s: cf1.go_to(position: (0.5, 0, 0.8) m, duration: 2 s)
at 9.5 s: cf1.land(duration: 2 s)
expect detected: param(cf1, \"deck.bcFlow2\") == 1
expect none_on_cf2: param(cf2, \"deck.bcFlow2\") == 0
expect ranged: log(cf1, \"range.zrange\") >= 800 during 5 s .. 6 s
expect ranged_high: log(cf1, \"range.zrange\") <= 900 during 5 s .. 6 s
expect flowing: eventually log(cf1, \"motion.deltaX\") <= -3 by 8 s
expect stepped: inside(cf1, box(min: (0.3, -0.2, 0.7) m, max: (0.7, 0.2, 0.95) m)) during 8.5 s .. 9.5 s
expect down: landed(cf1) during 12.5 s .. 13 s
")
endfunction()

write_flight(${dir}/flow.scn "")
check_file(${dir}/flow.scn 0 out)
if(NOT out MATCHES "PASS \\(7 expectations" OR
   NOT out MATCHES "pass  stepped: .* margin \\+0\\.0[2-9][0-9] m")
  message(FATAL_ERROR "a flow deck beneath the release:\n${out}")
endif()

write_flight(${dir}/flow_off.scn "  param \"motion.disable\" = 1\n")
check_file(${dir}/flow_off.scn 1 out)
if(NOT out MATCHES "fail  stepped: inside\\(cf1, [^\n]* margin -[0-9.]+ m at [0-9.]+ s \\(cf1\\)" OR
   NOT out MATCHES "pass  detected")
  message(FATAL_ERROR "the flow switched off still passed:\n${out}")
endif()

# A configuration without the flow deck's driver: refused at the line (the deck would be
# found and nothing would drive it: a drone without positioning).
file(WRITE ${dir}/no_driver.scn "scenario \"no driver\"
duration 3 s
drone cf1 at (0, 0, 0) m {
  positioning flowdeck
  firmware \"${vendor}\"
  set CONFIG_DECK_FLOW = n
}
")
check_file(${dir}/no_driver.scn 2 out)
if(NOT out MATCHES "no_driver\\.scn:5:12: error: cf1 has a flow deck, which the checkout's configuration cannot drive \\(CONFIG_DECK_FLOW is not set\\)")
  message(FATAL_ERROR "a flow deck without its driver was not refused at its line:\n${out}")
endif()

set(ukf_flight "duration 9 s
seed 3
drone cf1 at (0, 0, 0) m {
  positioning flowdeck
  estimator ukf
  firmware \"${vendor}\"
")
file(WRITE ${dir}/ukf_off.scn "scenario \"the UKF left out\"\n${ukf_flight}}
at 3 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
expect hold: altitude(cf1) >= 0.7 m during 6 s .. 8 s
")
check_file(${dir}/ukf_off.scn 2 out)
if(NOT out MATCHES "ukf_off\\.scn:7:12: error: cf1 flies the UKF, which the checkout's configuration leaves out \\(CONFIG_ESTIMATOR_UKF_ENABLE is not set\\)" OR
   NOT out MATCHES "help: add `set CONFIG_ESTIMATOR_UKF_ENABLE = y` to the block")
  message(FATAL_ERROR "estimator ukf on cf2_defconfig was not refused at its line:\n${out}")
endif()

file(WRITE ${dir}/ukf_on.scn "scenario \"the release's own UKF\"\n${ukf_flight}  set CONFIG_ESTIMATOR_UKF_ENABLE = y
}
at 3 s: cf1.takeoff(height: 0.8 m, duration: 2 s)
expect hold: altitude(cf1) >= 0.7 m during 6 s .. 8 s
")
check_file(${dir}/ukf_on.scn 1 out)
if(NOT out MATCHES "fail  hold: altitude\\(cf1\\) >= 0\\.7 m during 6 s \\.\\. 8 s  margin -[0-9.]+ m at [0-9.]+ s \\(cf1\\)")
  message(FATAL_ERROR "the release's UKF:\n${out}")
endif()
execute_process(COMMAND ${CRAZYSIM} run ${dir}/ukf_on.scn --csv ${dir}/ukf.csv --log sensorFilter.innoChTof
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(STRINGS ${dir}/ukf.csv rows REGEX "^7\\.000,")
if(NOT rows MATCHES ",cf1,.*,$")
  message(FATAL_ERROR "the release's UKF fused its ToF (sensorFilter.innoChTof is a number at 7 s): ${rows}\n${err}")
endif()
