# Configures and builds the libFuzzer targets (tests/fuzz/CMakeLists.txt) with clang-14 in
# a build directory of their own. The CTest fixture `fuzz.build` and `bash .ci/fuzz` run it.
#   cmake -DSRC=<source dir> -DBUILD=<fuzz build dir> [-DJOBS=N] -P build_fuzz.cmake
find_program(CLANGXX NAMES clang++-14 clang++ REQUIRED)
find_program(CCACHE ccache)
set(launcher "")
if(CCACHE)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SRC}/tests/fuzz -B ${BUILD} -DCMAKE_CXX_COMPILER=${CLANGXX}
          ${launcher}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz build failed (${rc}):\n${out}")
endif()
if(NOT DEFINED JOBS)
  set(JOBS 2)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} -j ${JOBS} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the fuzz targets failed:\n${out}")
endif()
