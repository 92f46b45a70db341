# examples/mpc_ground_station.cpp against `crazysim serve examples/mpc_ground_station.scn`:
# two drones, one MPC each over UDP, a short circle (7 s; the rms error counts after the
# first 5), then go_to and land. Checks that it connects, solves and tracks (a finite rms
# error), and that the served scenario's expectations hold; accuracy is docs/paper.md's
# business (a loaded machine delays the solves). The server takes free ports and the example
# starts on its ready line (tests/cli/data/with_server.sh); it stops at Ctrl-C (SIGINT) once
# the example is done.
set(dir ${OUT_DIR}/example_mpc_ground_station)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
get_filename_component(bin ${CRAZYSIM} DIRECTORY)
set(example ${bin}/examples/example_mpc_ground_station)
if(NOT EXISTS ${example})
  message(FATAL_ERROR "${example} is not built (it is part of the default build)")
endif()
execute_process(
  COMMAND sh ${SRC}/tests/cli/data/with_server.sh ${CRAZYSIM}
          ${SRC}/examples/mpc_ground_station.scn ${dir} ${example} --drones 2 --seconds 7
  RESULT_VARIABLE rc TIMEOUT 240)
file(READ ${dir}/client.txt client)
file(READ ${dir}/server.txt server)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "example_mpc_ground_station: exit ${rc}\n${client}\nserver:\n${server}")
endif()
foreach(k 1 2)
  string(REGEX MATCH "drone ${k}: ([0-9]+) solves \\(([0-9]+) failed\\), rms tracking error ([0-9.]+) m"
         m "${client}")
  if(NOT m)
    message(FATAL_ERROR "no solves and finite tracking error for drone ${k}:\n${client}")
  endif()
  if(CMAKE_MATCH_1 LESS 100)
    message(FATAL_ERROR "drone ${k}: only ${CMAKE_MATCH_1} solves in 7 s:\n${client}")
  endif()
endforeach()
string(REGEX MATCH "ready \\(base port ([0-9]+)\\)" m "${server}")
math(EXPR last "${CMAKE_MATCH_1} + 1")
foreach(part "udp://127.0.0.1:${last}" "stopped by Ctrl-C" "server exit 0")
  string(FIND "${server}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the server's output lacks '${part}':\n${server}")
  endif()
endforeach()
message(STATUS "${client}")
