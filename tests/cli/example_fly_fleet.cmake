# examples/fly_fleet.cpp against `crazysim serve`: four drones connect over UDP with the
# C++ client, take off, fly a square and land; the example exits 0 only if every drone
# did. The server takes free ports (`--base-port 0`) and the example starts on its ready
# line (tests/cli/data/with_server.sh); it stops at Ctrl-C (SIGINT) once the example is done.
set(dir ${OUT_DIR}/example_fly_fleet)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
get_filename_component(bin ${CRAZYSIM} DIRECTORY)
set(example ${bin}/examples/example_fly_fleet)
if(NOT EXISTS ${example})
  message(FATAL_ERROR "${example} is not built (it is part of the default build)")
endif()
file(WRITE ${dir}/fleet.scn [=[
scenario "four drones for the fly_fleet example"
duration 120 s
seed 1
fleet cf = line(count: 4, spacing: 1 m)
expect not crashed(all)
]=])
execute_process(
  COMMAND sh ${SRC}/tests/cli/data/with_server.sh ${CRAZYSIM} ${dir}/fleet.scn ${dir}
          ${example} --drones 4
  RESULT_VARIABLE rc TIMEOUT 240)
file(READ ${dir}/client.txt client)
file(READ ${dir}/server.txt server)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "example_fly_fleet: exit ${rc}\n${client}\nserver:\n${server}")
endif()
foreach(part "connected to 4 drones" "4 of 4 drones took off and landed")
  string(FIND "${client}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the example's output lacks '${part}':\n${client}")
  endif()
endforeach()
string(REGEX MATCH "ready \\(base port ([0-9]+)\\)" m "${server}")
math(EXPR last "${CMAKE_MATCH_1} + 3")
foreach(part "udp://127.0.0.1:${last}" "stopped by Ctrl-C" "server exit 0")
  string(FIND "${server}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the server's output lacks '${part}':\n${server}")
  endif()
endforeach()
message(STATUS "${client}")
