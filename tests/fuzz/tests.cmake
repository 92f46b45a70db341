# Included from tests/CMakeLists.txt: the libFuzzer targets (tests/fuzz/CMakeLists.txt), in
# a clang build of their own (build/tests/fuzz_build, made by the test fuzz.build, never by
# `cmake --build build`), each run for CRAZYSIM_FUZZ_SECONDS (default 6 s; the front end
# CRAZYSIM_FUZZ_FRONTEND_SECONDS, 20 s; see docs/testing.md) as the test fuzz.TARGET.
# Longer runs by hand: `bash .ci/fuzz`.
set(CRAZYSIM_FUZZ_SECONDS 6 CACHE STRING "Seconds each fuzz target runs under CTest")
# The front end's seeds are the repository's 200 scenarios, slow to replay under the
# sanitizers: it gets the time to run them and mutate some.
set(CRAZYSIM_FUZZ_FRONTEND_SECONDS 20 CACHE STRING "Seconds fuzz.frontend runs under CTest")
set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/fuzz_build)
add_test(NAME fuzz.build
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DBUILD=${fuzz_build}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/build_fuzz.cmake)
set_tests_properties(fuzz.build PROPERTIES TIMEOUT 1200 FIXTURES_SETUP fuzz_targets
  LABELS fuzz)
set(fuzz_targets fuzz_frontend fuzz_json_readers fuzz_app_config fuzz_kconfig fuzz_crtp_all
    fuzz_crtp_log fuzz_crtp_param fuzz_crtp_commander fuzz_crtp_hlc fuzz_crtp_localization
    fuzz_crtp_mem fuzz_crtp_platform)
foreach(t ${fuzz_targets})
  string(REGEX REPLACE "^fuzz_" "" name ${t})
  set(seconds ${CRAZYSIM_FUZZ_SECONDS})
  if(t STREQUAL "fuzz_frontend")
    set(seconds ${CRAZYSIM_FUZZ_FRONTEND_SECONDS})
  endif()
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DBUILD=${fuzz_build} -DFUZZER=${t}
            -DSECONDS=${seconds} -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED fuzz_targets
    LABELS fuzz)
endforeach()
