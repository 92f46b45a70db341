# CTest driver: configures and builds tests/dsl/fuzz with clang-14, then runs the fuzzer
# for a fixed number of runs from a fixed seed over a corpus of the project's own
# scenarios and golden files. Fails when the fuzzer finds a crash, leak, hang or UB.
#   cmake -DSRC=<source dir> -DOUT=<scratch dir> [-DRUNS=N] -P run_fuzz.cmake
if(NOT DEFINED RUNS)
  set(RUNS 20000)
endif()
set(build ${OUT}/dsl_fuzz_build)
find_program(CLANGXX NAMES clang++-14 clang++ REQUIRED)
find_program(CCACHE ccache)
set(launcher "")
if(CCACHE AND DEFINED ENV{CCACHE_DIR})
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SRC}/tests/dsl/fuzz -B ${build} -DCMAKE_CXX_COMPILER=${CLANGXX}
          ${launcher}
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz build failed (${rc})")
endif()
include(ProcessorCount)
ProcessorCount(jobs)
if(jobs EQUAL 0)
  set(jobs 2)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${build} -j ${jobs} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the fuzz target failed:\n${out}")
endif()

# The corpus: every scenario the project has, copied so that the fuzzer may add to it.
set(corpus ${build}/corpus)
file(REMOVE_RECURSE ${corpus})
file(MAKE_DIRECTORY ${corpus})
file(GLOB_RECURSE seeds ${SRC}/scenarios/*.scn ${SRC}/tutorials/*.scn ${SRC}/tests/dsl/golden/*.scn
     ${SRC}/examples/*.scn)
foreach(s ${seeds})
  file(COPY ${s} DESTINATION ${corpus})
endforeach()
file(WRITE ${corpus}/tiny.scn "drone cf1 at (0, 0, 0) m\nat 1 s: cf1.takeoff(height: 1 m)\n")

execute_process(
  COMMAND ${build}/fuzz_frontend -runs=${RUNS} -seed=1 -max_len=4096 -timeout=30 -max_total_time=240
          -rss_limit_mb=2048 -print_final_stats=1 ${corpus}
  WORKING_DIRECTORY ${build}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" units "${out}")
message(STATUS "fuzz_frontend: ${units}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a problem (exit ${rc}):\n${out}")
endif()
