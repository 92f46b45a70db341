# Drones on the vendored crazyflie-firmware release (../shared/vendor/crazyflie-firmware, or
# /work/shared/vendor/...), named by `firmware "DIR"` in scenarios, through `crazysim check`:
# - a fleet with two drones on the release beside one on the re-implementation passes the
#   show's expectations, and gives the same report (timing aside) with -j 1 and -j 2;
# - a failed ASSERT in a drone's firmware mid-flight is an event naming the drone and the
#   firmware's file:line, and the verdict fails, naming that drone;
# - a copy of the release with one default changed in a platform header and a log variable
#   added to stabilizer.c: the flight shows both, after only `crazysim check`;
# - a copy with a file that does not compile: exit 2, the compiler's located error at the
#   scenario's `firmware` line;
# - a Kconfig choice the platform cannot simulate (`set CONFIG_DECK_FORCE = "bcFlow2"`) is
#   refused at the `firmware` line, a `set` without a `firmware` line at the `set`.
# Without the vendored release the test is skipped with a message.
include(${SRC}/tests/support/vendored_release.cmake)
require_vendored_release("the vendored crazyflie-firmware release (../shared/vendor) is absent")
set(dir ${OUT_DIR}/firmware_flight)
file(REMOVE_RECURSE ${dir})
set(ENV{CRAZYSIM_CACHE_DIR} ${dir}/cache)

function(check_file file expect_rc out_var)
  execute_process(COMMAND ${CRAZYSIM} check ${file} -v ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expect_rc})
    message(FATAL_ERROR "${file}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

function(strip_timing json_text out_var)
  string(JSON n LENGTH "${json_text}" scenarios)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON json_text REMOVE "${json_text}" scenarios ${i} timing)
  endforeach()
  string(JSON json_text REMOVE "${json_text}" statistics)
  set(${out_var} "${json_text}" PARENT_SCOPE)
endfunction()

# 1. A mixed fleet.
file(WRITE ${dir}/fleet.scn "scenario \"two drones on the release, one on the re-implementation\"
duration 12 s
mocap { rate 100 Hz; noise 0.5 mm; latency 5 ms }
fleet real = line(count: 2, spacing: 1 m) {
  firmware \"${vendor}\"
}
drone sim at (0, 1, 0) m
at 1 s: real.takeoff(height: 1 m, duration: 2 s)
at 1 s: sim.takeoff(height: 1 m, duration: 2 s)
at 5 s: real1.go_to(position: (0.5, 0, 1) m, duration: 2 s)
at 9 s: real.land(duration: 2 s)
at 9 s: sim.land(duration: 2 s)
expect altitude(real1) <= 1.2 m
expect altitude(real1) >= 0.97 m during 5 s .. 9 s
expect altitude(real2) >= 0.97 m during 5 s .. 9 s
expect altitude(sim) >= 0.97 m during 5 s .. 9 s
expect log(real1, \"stateEstimate.x\") >= 0.45 during 7.5 s .. 9 s
expect landed(real) during 11.5 s .. 12 s
expect landed(sim) during 11.5 s .. 12 s
expect separation(real) >= 0.4 m
")
check_file(${dir}/fleet.scn 0 out --json ${dir}/j1.json -j 1)
if(NOT out MATCHES "PASS \\(8 expectations")
  message(FATAL_ERROR "the mixed fleet:\n${out}")
endif()
check_file(${dir}/fleet.scn 0 out2 --json ${dir}/j2.json -j 2)
file(READ ${dir}/j1.json a)
file(READ ${dir}/j2.json b)
strip_timing("${a}" a)
strip_timing("${b}" b)
if(NOT a STREQUAL b)
  file(WRITE ${dir}/j1.notiming.json "${a}")
  file(WRITE ${dir}/j2.notiming.json "${b}")
  message(FATAL_ERROR "-j 1 and -j 2 differ: compare ${dir}/j1.notiming.json and j2.notiming.json")
endif()

# 2. A failed ASSERT mid-flight: system.c's doAssert param runs ASSERT_FAILED().
file(WRITE ${dir}/assert.scn "scenario \"an assert in flight\"
duration 6 s
mocap { rate 100 Hz; noise 0.5 mm; latency 5 ms }
drone cf1 at (0, 0, 0) m { firmware \"${vendor}\" }
drone cf2 at (1, 0, 0) m { firmware \"${vendor}\" }
at 1 s: cf1.takeoff(height: 1 m, duration: 2 s)
at 1 s: cf2.takeoff(height: 1 m, duration: 2 s)
at 4 s: cf1.set \"system.doAssert\" = 1
expect altitude(cf1) >= 0.9 m during 4.5 s .. 6 s
expect altitude(cf2) >= 0.9 m during 4.5 s .. 6 s
")
check_file(${dir}/assert.scn 1 out)
if(NOT out MATCHES "event at 4\\.[0-9]+ s: cf1 firmware_assert: cf1's firmware stopped at [0-9]+ ms after power-on: (ASSERT\\([^)]*\\) failed|ASSERT_FAILED\\(\\)) at src/modules/src/system\\.c:[0-9]+")
  message(FATAL_ERROR "the assert's event:\n${out}")
endif()
if(NOT out MATCHES "fail  altitude\\(cf1\\) >= 0\\.9 m during 4\\.5 s \\.\\. 6 s  margin -[0-9.]+ m at [0-9.]+ s \\(cf1\\)")
  message(FATAL_ERROR "the verdict must fail naming cf1:\n${out}")
endif()

# 3. A user's copy with two changes, seen after only `crazysim check`.
set(copy ${dir}/my-firmware)
file(COPY ${vendor}/ DESTINATION ${copy})
file(READ ${copy}/src/platform/interface/platform_defaults_cf2.h h)
string(REGEX REPLACE "#define PID_ROLL_RATE_KP +[0-9.]+f?" "#define PID_ROLL_RATE_KP 123.0f" h2 "${h}")
if(h2 STREQUAL h)
  message(FATAL_ERROR "PID_ROLL_RATE_KP not found in platform_defaults_cf2.h")
endif()
file(WRITE ${copy}/src/platform/interface/platform_defaults_cf2.h "${h2}")
file(APPEND ${copy}/src/modules/src/stabilizer.c "
static float mySquaredThrust;
LOG_GROUP_START(myLog)
LOG_ADD(LOG_FLOAT, tick, &mySquaredThrust)
LOG_GROUP_STOP(myLog)
")
file(WRITE ${dir}/copy.scn "scenario \"my changes\"
duration 2 s
drone cf1 at (0, 0, 0) m { firmware \"my-firmware\" }
expect param(cf1, \"pid_rate.roll_kp\") == 123
expect log(cf1, \"myLog.tick\") == 0
")
check_file(${dir}/copy.scn 0 out)
if(NOT out MATCHES "PASS \\(2 expectations")
  message(FATAL_ERROR "the changed copy:\n${out}")
endif()
# ... and the release itself has neither.
file(WRITE ${dir}/stock.scn "scenario \"the release\"
duration 1 s
drone cf1 at (0, 0, 0) m { firmware \"${vendor}\" }
expect param(cf1, \"pid_rate.roll_kp\") == 123
")
check_file(${dir}/stock.scn 1 out)

# 4. A copy that does not compile.
file(APPEND ${copy}/src/modules/src/stabilizer.c "\nint broken(void) { return not_declared_anywhere; }\n")
file(WRITE ${dir}/broken.scn "scenario \"broken\"
duration 1 s
drone cf1 at (0, 0, 0) m {
  firmware \"my-firmware\"
}
expect altitude(cf1) <= 1 m
")
check_file(${dir}/broken.scn 2 out)
if(NOT out MATCHES "broken\\.scn:4:12: error: the checkout `my-firmware` does not build:.*src/modules/src/stabilizer\\.c:[0-9]+:[0-9]+: error: .+not_declared_anywhere.+ undeclared")
  message(FATAL_ERROR "the broken copy:\n${out}")
endif()
# 5. Kconfig choices in the block: one the platform cannot simulate is refused at the
# `firmware` line; `set` without a `firmware` line is an error at the `set`; `stored` on
# a checkout is accepted (the firmware stores it, tests/runtime/fwloop).
file(WRITE ${dir}/config.scn "scenario \"config lines\"
duration 1 s
drone cf1 at (0, 0, 0) m {
  firmware \"${vendor}\"
  set CONFIG_DECK_FORCE = \"bcFlow2\"
}
drone cf2 at (1, 0, 0) m {
  set CONFIG_ESTIMATOR_UKF_ENABLE = y
}
drone cf3 at (2, 0, 0) m {
  firmware \"${vendor}\"
  stored \"pm.lowVoltage\" = 3.3
}
expect altitude(cf1) <= 1 m
")
check_file(${dir}/config.scn 2 out)
if(NOT out MATCHES "config\\.scn:4:12: error: the checkout's configuration chooses what crazysim cannot simulate: CONFIG_DECK_FORCE=.bcFlow2. \\(no deck driver is simulated\\)" OR
   NOT out MATCHES "config\\.scn:8:7: error: cf2's block chooses Kconfig options without a `firmware` line" OR
   out MATCHES "config\\.scn:12:")  # `stored` on a checkout is the firmware's own store
  message(FATAL_ERROR "the config lines:\n${out}")
endif()
message(STATUS "firmware flight: the release flies in a mixed fleet (same report on -j 1 and -j 2), an ASSERT is a located event, a user's changes are flown, a broken copy is a located error")
