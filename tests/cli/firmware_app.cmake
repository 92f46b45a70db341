# An app built into the vendored crazyflie-firmware release (`app "DIR"` beside
# `firmware "DIR"`), as the real build's out-of-tree apps are: examples/apps/oot_controller's
# app-config (CONFIG_CONTROLLER_OOT=y) merged into the checkout's configuration, its sources
# linked into the firmware; the release's own controller.c flies it ("Using OutOfTree (6)
# controller" on the console, stabilizer.controller == 6) in closed loop. A C++ app is
# refused at the line (the firmware is C). Skipped without the vendored release.
include(${SRC}/tests/support/vendored_release.cmake)
require_vendored_release("the vendored crazyflie-firmware release (../shared/vendor) is absent")
set(dir ${OUT_DIR}/firmware_app)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(ENV{CRAZYSIM_CACHE_DIR} ${dir}/cache)

file(WRITE ${dir}/oot.scn "scenario \"an out-of-tree controller inside the release\"
duration 8 s
seed 4
drone cf1 at (0, 0, 0) m {
  firmware \"${vendor}\"
  app \"${SRC}/examples/apps/oot_controller\"
}
drone cf2 at (1, 0, 0) m { app \"${SRC}/examples/apps/oot_controller\" }
at 1 s: [cf1, cf2].takeoff(height: 1 m, duration: 2 s)
at 5.5 s: [cf1, cf2].land(duration: 2 s)
expect altitude([cf1, cf2]) >= 0.9 m during 3.5 s .. 5.5 s
expect param([cf1, cf2], \"stabilizer.controller\") == 6
expect landed([cf1, cf2]) during 7.8 s .. 8 s
")
execute_process(COMMAND ${CRAZYSIM} check ${dir}/oot.scn -v --json ${dir}/oot.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "PASS \\(3 expectations")
  message(FATAL_ERROR "the app inside the release: exit ${rc}\n${out}\n${err}")
endif()
file(READ ${dir}/oot.json report)
string(JSON lines GET "${report}" scenarios 0 console 0 lines)
if(NOT lines MATCHES "CONTROLLER: Using OutOfTree \\(6\\) controller" OR
   NOT lines MATCHES "GEOCTRL: geometric controller ready")
  message(FATAL_ERROR "cf1's console does not show the app's controller flying:\n${lines}")
endif()

# A C++ app cannot be built into the firmware: an error at the scenario's line, exit 2.
file(WRITE ${dir}/cxx.scn "scenario \"a C++ app inside the release\"
duration 1 s
drone cf1 at (0, 0, 0) m {
  firmware \"${vendor}\"
  app \"${SRC}/tests/runtime/apps/data/quick_exit_cpp\"
}
expect altitude(cf1) <= 1 m
")
execute_process(COMMAND ${CRAZYSIM} check ${dir}/cxx.scn
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT "${out}${err}" MATCHES "cxx\\.scn:4:[0-9]+: error: the checkout .* does not build:.*an app built into a checkout is compiled as the firmware is, in C")
  message(FATAL_ERROR "the C++ app: exit ${rc}\n${out}\n${err}")
endif()
message(STATUS "firmware app: an out-of-tree controller built into the release flies it; a C++ app is refused")
