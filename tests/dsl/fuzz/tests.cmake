# Included from tests/CMakeLists.txt: the dsl front end's libFuzzer run, in its own clang build.
add_test(NAME dsl.fuzz_frontend
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/dsl/fuzz/run_fuzz.cmake)
set_tests_properties(dsl.fuzz_frontend PROPERTIES TIMEOUT 600 LABELS fuzz)
