# `crazysim firmware diff` against the vendored crazyflie-firmware release
# (../shared/vendor/crazyflie-firmware, or /work/shared/vendor/...):
# - scenarios/show.scn and a two-drone motion-capture fleet agree within the thresholds
#   measured today (docs/firmware-fidelity.md), exit 0, with every default variable
#   present on both sides and 1 kHz samples;
# - with the default tolerances (supervisor.info's 0 included: its "HL trajectory finished"
#   bit before the first plan was the last difference of its state, fixed) only the known
#   touchdown difference of stateEstimate.vz fails, exit 1, and the state agrees exactly;
# - a variable only the re-implementation has is listed as such; a name neither has,
#   a folder that is no checkout, a `--set` that is no CONFIG_ line and a scenario with
#   errors exit 2.
# Without the vendored release the test is skipped with a message.
include(${SRC}/tests/support/vendored_release.cmake)
require_vendored_release("the vendored crazyflie-firmware release (../shared/vendor) is absent")
set(dir ${OUT_DIR}/firmware_diff)
file(REMOVE_RECURSE ${dir}/runs)
file(MAKE_DIRECTORY ${dir}/runs)
# Kept between runs: the release is built once (about 20 s), then reused.
set(ENV{CRAZYSIM_CACHE_DIR} ${dir}/cache)

function(diff file expect_rc out_var)
  execute_process(COMMAND ${CRAZYSIM} firmware diff ${file} --against ${vendor} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expect_rc})
    message(FATAL_ERROR "diff ${file} ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

# The largest difference of `name` over every drone of a JSON report, checked against a
# bound measured today (a regression in either firmware path moves it).
function(expect_max json name bound)
  string(JSON drones LENGTH "${json}" drones)
  math(EXPR last_d "${drones} - 1")
  set(found FALSE)
  foreach(d RANGE ${last_d})
    string(JSON nv LENGTH "${json}" drones ${d} variables)
    math(EXPR last_v "${nv} - 1")
    foreach(v RANGE ${last_v})
      string(JSON n GET "${json}" drones ${d} variables ${v} name)
      if(n STREQUAL name)
        string(JSON missing ERROR_VARIABLE no_missing GET "${json}" drones ${d} variables ${v} missing)
        if(no_missing STREQUAL "NOTFOUND")
          message(FATAL_ERROR "${name} is missing on the ${missing} side")
        endif()
        string(JSON m GET "${json}" drones ${d} variables ${v} max)
        if(m GREATER ${bound})
          message(FATAL_ERROR "${name}: max difference ${m} above ${bound} (drone ${d})")
        endif()
        set(found TRUE)
      endif()
    endforeach()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "${name} is not in the report")
  endif()
endfunction()

# 1. The show, within today's thresholds.
set(today --tolerance stateEstimate.vz=1.5)
diff(${SRC}/scenarios/show.scn 0 json --json ${today})
string(JSON samples GET "${json}" samples)
if(NOT samples EQUAL 12001)
  message(FATAL_ERROR "show.scn: ${samples} samples, expected 12001 (1 kHz over 12 s)")
endif()
string(JSON v GET "${json}" verdicts checkout)
if(NOT v STREQUAL "pass")
  message(FATAL_ERROR "show.scn on the release: verdict ${v}")
endif()
expect_max("${json}" truth.position 0.02)
expect_max("${json}" stateEstimate.x 0.02)
expect_max("${json}" stateEstimate.z 0.03)
expect_max("${json}" stateEstimate.yaw 1)
expect_max("${json}" ctrltarget.z 0.001)
expect_max("${json}" controller.cmd_thrust 600)
expect_max("${json}" motor.m1 4000)
expect_max("${json}" motor.m4 4000)

# 2. The defaults: the supervisor's state word agrees at every tick (no bit differs), and
#    only the touchdown's vertical speed is named.
diff(${SRC}/scenarios/show.scn 1 out)
if(NOT out MATCHES "supervisor\\.info +0 +0 +[0-9.]+ +0 +-")
  message(FATAL_ERROR "the supervisor's state line:\n${out}")
endif()
if(NOT out MATCHES "1 above tolerance: cf1 stateEstimate\\.vz\n")
  message(FATAL_ERROR "the summary:\n${out}")
endif()

# 3. Two drones under motion capture (one away from the origin), a variable only the
#    re-implementation has, and a --tolerance for it.
file(WRITE ${dir}/runs/pair.scn "scenario \"two drones, motion capture\"
duration 6 s
seed 5
mocap { rate 100 Hz; noise 0.5 mm; latency 4 ms }
fleet cf = line(count: 2, spacing: 1 m)
at 0.5 s: cf.takeoff(height: 0.8 m, duration: 1.5 s)
at 4 s: cf.land(duration: 1.5 s)
expect not crashed(cf)
")
# At touchdown (5.65 s) the estimators part for about 0.3 s: z up to 8 cm, vz up to
# 1.8 m/s (docs/firmware-fidelity.md); the second drone's first pose is fused 2 ms later
# on the checkout (its 100 Hz estimator phase): x differs by its 1 m start for 2 ms.
diff(${dir}/runs/pair.scn 0 out --tolerance stateEstimate.vz=2.5
     --tolerance stateEstimate.z=0.15 --log navFilter.Px --tolerance truth.position=0.03
     --tolerance stateEstimate.x=1.1)
if(NOT out MATCHES "navFilter\\.Px +[^\n]*not in the checkout firmware")
  message(FATAL_ERROR "a variable only the re-implementation has:\n${out}")
endif()
if(NOT out MATCHES "cf2 \\(its checkout booted [0-9]+ ms before t = 0\\)")
  message(FATAL_ERROR "the second drone's table:\n${out}")
endif()

# 4. Errors: exit 2.
diff(${dir}/runs/pair.scn 2 out --log nosuch.thing)
if(NOT out MATCHES "--log nosuch\\.thing: neither firmware has this log variable")
  message(FATAL_ERROR "an unknown name:\n${out}")
endif()
execute_process(COMMAND ${CRAZYSIM} firmware diff ${dir}/runs/pair.scn --against ${dir}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "is not a crazyflie-firmware checkout")
  message(FATAL_ERROR "not a checkout: exit ${rc}\n${out}${err}")
endif()
file(WRITE ${dir}/runs/broken.scn "scenario \"broken\"\nduration 2 s\ndrone cf1 at (0, 0) m\n")
diff(${dir}/runs/broken.scn 2 out)
if(NOT out MATCHES "broken\\.scn:3")
  message(FATAL_ERROR "a scenario with errors:\n${out}")
endif()
diff(${dir}/runs/pair.scn 2 out --set NOT_A_CONFIG=1)
if(NOT out MATCHES "--set NOT_A_CONFIG=1: expected CONFIG_NAME=VALUE")
  message(FATAL_ERROR "a --set that is no Kconfig line:\n${out}")
endif()
