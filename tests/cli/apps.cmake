# Apps in the loop: the example apps fly; a fleet on an app gives the same report bytes
# with -j 1 and -j 2; a compile error is a diagnostic at the `app` line (exit 2); a fault
# in app code ends that run with exit 3 while the other runs of the suite are reported.
set(dir ${OUT_DIR}/apps)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
set(ENV{CRAZYSIM_CACHE_DIR} ${OUT_DIR}/app_cache)

file(GLOB examples ${SRC}/examples/apps/*.scn)
execute_process(COMMAND ${CRAZYSIM} check ${examples} -j 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the example apps: exit ${rc}\n${out}\n${err}")
endif()

file(WRITE ${dir}/fleet.scn "scenario \"16 drones on an app\"
duration 4 s
seed 9
fleet cf = grid(rows: 4, cols: 4, spacing: 1 m) {
  app \"${SRC}/examples/apps/oot_controller\"
}
at 0.5 s: cf.takeoff(height: 0.8 m, duration: 1.5 s)
expect altitude(cf) <= 1 m
")
foreach(j 1 2)
  execute_process(COMMAND ${CRAZYSIM} check ${dir}/fleet.scn -j ${j} --quiet --json ${dir}/j${j}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fleet -j ${j}: exit ${rc}\n${out}\n${err}")
  endif()
  file(READ ${dir}/j${j}.json text)
  string(JSON text REMOVE "${text}" scenarios 0 timing)
  set(report${j} "${text}")
endforeach()
if(NOT report1 STREQUAL report2)
  message(FATAL_ERROR "the report differs between -j 1 and -j 2: ${dir}/j1.json, j2.json")
endif()

file(WRITE ${dir}/bad.scn "scenario \"an app that does not compile\"
duration 1 s
drone cf1 at (0, 0, 0) m {
  app \"${SRC}/tests/runtime/apps/data/bad_syntax\"
}
")
execute_process(COMMAND ${CRAZYSIM} check ${dir}/bad.scn
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT "${out}${err}" MATCHES "bad.scn:4:[0-9]+: error: the app `[^`]*bad_syntax` does not build: src/bad.c:5:[0-9]+: error:")
  message(FATAL_ERROR "a compile error: exit ${rc} (expected 2)\n${out}\n${err}")
endif()
execute_process(COMMAND ${CRAZYSIM} app build ${SRC}/tests/runtime/apps/data/bad_syntax
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "src/bad.c:5:[0-9]+: error:")
  message(FATAL_ERROR "app build of a bad app: exit ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${CRAZYSIM} app build ${SRC}/examples/apps/hello_world
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "app.so")
  message(FATAL_ERROR "app build: exit ${rc}\n${out}\n${err}")
endif()

file(WRITE ${dir}/crash.scn "scenario \"a controller that crashes\"
duration 2 s
drone cf1 at (0, 0, 0) m {
  app \"${SRC}/tests/runtime/apps/data/crash_controller\"
}
")
execute_process(COMMAND ${CRAZYSIM} check ${dir}/crash.scn ${SRC}/examples/apps/hello_world.scn
                        --json ${dir}/crash.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3 OR NOT "${out}${err}" MATCHES "crash.scn:4:[0-9]+: error: app fault: drone cf1, app [^:]*crash_controller: segmentation fault \\(address 0x0\\) in controllerOutOfTree \\(controllerOutOfTree at [^)]*crash.c:16\\), at 0.50")
  message(FATAL_ERROR "a crash: exit ${rc} (expected 3)\n${out}\n${err}")
endif()
file(READ ${dir}/crash.json report)
string(JSON n LENGTH "${report}" scenarios)
string(JSON v1 GET "${report}" scenarios 1 verdict)
if(NOT n EQUAL 2 OR NOT v1 STREQUAL "pass")
  message(FATAL_ERROR "the suite's other run: ${n} runs, second ${v1}\n${report}")
endif()

# Issue 23: an app that calls exit(0) (from a task, in C) must not end the suite with exit 0
# and no report. It stops that drone (an app_exit event naming drone, app and call, motors
# stopped); the suite finishes, writes both reports, and fails on that run's expectations.
file(WRITE ${dir}/exit_call.scn "scenario \"an app that calls exit(0)\"
duration 3 s
drone cf1 at (0, 0, 0) m {
  app \"${SRC}/tests/runtime/apps/data/exit_task\"
}
at 0.5 s: cf1.takeoff(height: 0.6 m, duration: 1 s)
expect altitude(cf1) >= 0.4 m during 2.5 s .. 3 s
")
file(REMOVE ${dir}/exit.json ${dir}/exit.xml)
execute_process(COMMAND ${CRAZYSIM} check ${SRC}/examples/apps/hello_world.scn ${dir}/exit_call.scn
                        --json ${dir}/exit.json --junit ${dir}/exit.xml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT EXISTS ${dir}/exit.json OR NOT EXISTS ${dir}/exit.xml)
  message(FATAL_ERROR "exit(0) in an app: exit ${rc} (expected a failure) and both reports\n${out}\n${err}")
endif()
file(READ ${dir}/exit.json report)
string(JSON n LENGTH "${report}" scenarios)
set(verdicts "")
set(found "")
foreach(i 0 1)  # in the report's order (failures first)
  string(JSON file GET "${report}" scenarios ${i} file)
  string(JSON v GET "${report}" scenarios ${i} verdict)
  get_filename_component(name ${file} NAME)
  list(APPEND verdicts "${name}=${v}")
  if(name STREQUAL "exit_call.scn")
    string(JSON n_events LENGTH "${report}" scenarios ${i} events)
    math(EXPR last "${n_events} - 1")
    foreach(k RANGE 0 ${last})
      string(JSON kind GET "${report}" scenarios ${i} events ${k} kind)
      if(kind STREQUAL "app_exit")
        string(JSON found GET "${report}" scenarios ${i} events ${k} detail)
      endif()
    endforeach()
  endif()
endforeach()
list(SORT verdicts)
if(NOT n EQUAL 2 OR NOT verdicts STREQUAL "exit_call.scn=fail;hello_world.scn=pass")
  message(FATAL_ERROR "exit(0): ${n} runs, verdicts ${verdicts}\n${report}")
endif()
if(NOT found MATCHES "^drone cf1, app [^:]*exit_task: called exit\\(0\\) in finisher \\([^)]*exiting.c:11\\), at 0.30[0-9] s; motors stopped$")
  message(FATAL_ERROR "exit(0): the app_exit event is `${found}`\n${report}")
endif()
file(READ ${dir}/exit.xml junit)
if(NOT junit MATCHES "cf1 app_exit: drone cf1" OR NOT junit MATCHES "<failure")
  message(FATAL_ERROR "exit(0): the JUnit report lacks the event or the failure\n${junit}")
endif()

# The console: `run --console` prints every line as TIME DRONE: text; JSON keeps them.
execute_process(COMMAND ${CRAZYSIM} run ${SRC}/examples/apps/hello_world.scn --console
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "0.001 cf1: HELLOWORLD: Waiting for activation ...\n"
   OR NOT out MATCHES "\n2.001 cf1: HELLOWORLD: Hello World! \\(1 at 2001 ms\\)\n")
  message(FATAL_ERROR "run --console: exit ${rc}\n${out}\n${err}")
endif()
execute_process(COMMAND ${CRAZYSIM} check ${SRC}/examples/apps/hello_world.scn --quiet
                        --json ${dir}/console.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${dir}/console.json report)
string(JSON drone GET "${report}" scenarios 0 console 0 drone)
string(JSON text GET "${report}" scenarios 0 console 0 lines 1 text)
string(JSON t GET "${report}" scenarios 0 console 0 lines 1 t_s)
if(NOT rc EQUAL 0 OR NOT drone STREQUAL "cf1" OR NOT text STREQUAL "HELLOWORLD: Hello World! (1 at 2001 ms)"
   OR t LESS 2.0005 OR t GREATER 2.0015)
  message(FATAL_ERROR "the JSON report's console: ${drone} ${t} ${text}\n${report}")
endif()
