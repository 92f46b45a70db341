# tests/<layer>/... mirrors the source tree; one GoogleTest binary per layer.
include(GoogleTest)
# `crazysim check` shards itself when a CI engine's variables are set (runtime/cli/ci_shard.h):
# the tests run without them, whatever CI runs the tests (the documentation's commands,
# tests/docs/markdown.cpp, unset them in their shell: gtest_discover_tests splits a list).
set(CRAZYSIM_NO_CI_SHARD
  "CI_NODE_INDEX=unset:;CI_NODE_TOTAL=unset:;TEST_SHARD_INDEX=unset:;TEST_TOTAL_SHARDS=unset:;TEST_SHARD_STATUS_FILE=unset:;JOB_COMPLETION_INDEX=unset:;CRAZYSIM_SHARD_TOTAL=unset:;SLURM_ARRAY_TASK_ID=unset:;SLURM_ARRAY_TASK_COUNT=unset:;SLURM_ARRAY_TASK_MIN=unset:;SLURM_ARRAY_TASK_STEP=unset:")
foreach(layer firmware dsl runtime)
  file(GLOB_RECURSE ${layer}_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  list(FILTER ${layer}_TESTS EXCLUDE REGEX "/firmware/differential/")  # their own binary, below
  if(${layer}_TESTS)
    add_executable(${layer}_tests ${${layer}_TESTS})
    target_link_libraries(${layer}_tests PRIVATE ${layer} GTest::gtest GTest::gtest_main)
    target_include_directories(${layer}_tests PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${layer}_tests PRIVATE
      CRAZYSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CRAZYSIM_BINARY="$<TARGET_FILE:crazysim>")
    gtest_discover_tests(${layer}_tests DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT
      "CRAZYSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};CRAZYSIM_CACHE_DIR=${PROJECT_BINARY_DIR}/app_cache")
  endif()
endforeach()
# The SDK's struct layouts as C and C++ apps see them (tests/firmware/sdk/layout_test.cpp).
add_library(sdk_layout_probes OBJECT firmware/sdk/layout_probe.c firmware/sdk/layout_probe_cxx.cpp)
target_include_directories(sdk_layout_probes PRIVATE ${CRAZYSIM_SDK_INCLUDE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/firmware/sdk)
target_link_libraries(firmware_tests PRIVATE sdk_layout_probes)
if(TARGET runtime_tests)
  target_link_libraries(runtime_tests PRIVATE runtime_cli)  # tests/runtime/cli too
  add_dependencies(runtime_tests crazysim)
  crazysim_export_sdk(runtime_tests)  # the tests load apps (tests/runtime/apps)
  # The STL differential test's reference evaluator and its helpers (tests/runtime/monitor).
  target_sources(runtime_tests PRIVATE
    runtime/monitor/stl_reference.cpp runtime/monitor/stl_formula_printer.cpp
    runtime/monitor/stl_formula_generator.cpp runtime/monitor/stl_shrink.cpp
    runtime/monitor/stl_traces.cpp)
endif()

# The re-implementation against the real firmware (tests/firmware/differential): the
# vendored release built by runtime/fwbuild into firmware.so (cached in app_cache) and its
# pure functions called beside crazysim's on the same inputs. Without the release each
# test is skipped (GTEST_SKIP, "SKIP: ...").
file(GLOB FIRMWARE_DIFFERENTIAL_TESTS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/firmware/differential/*_test.cpp)
add_executable(firmware_differential_tests ${FIRMWARE_DIFFERENTIAL_TESTS}
  ${CMAKE_CURRENT_SOURCE_DIR}/firmware/differential/real_firmware.cpp)
target_link_libraries(firmware_differential_tests PRIVATE firmware runtime_fwbuild
  GTest::gtest GTest::gtest_main)
target_include_directories(firmware_differential_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(firmware_differential_tests PRIVATE
  CRAZYSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The SDK's math3d.h against the release's (math3d_test.cpp): one probe compiled against
# each header with the same flags; the release's is only read, at build time.
add_library(math3d_probe_sdk OBJECT firmware/differential/math3d_probe.c)
target_include_directories(math3d_probe_sdk PRIVATE ${CRAZYSIM_SDK_INCLUDE_DIR})
target_compile_definitions(math3d_probe_sdk PRIVATE M3D_PREFIX=sdk_)
target_compile_options(math3d_probe_sdk PRIVATE -fno-strict-aliasing)  # as the firmware's build
target_link_libraries(firmware_differential_tests PRIVATE math3d_probe_sdk m)
set(real_math3d_dir "")
foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/vendor/crazyflie-firmware
                  /work/shared/vendor/crazyflie-firmware)
  if(EXISTS ${candidate}/src/modules/interface/math3d.h AND real_math3d_dir STREQUAL "")
    set(real_math3d_dir ${candidate}/src/modules/interface)
  endif()
endforeach()
if(NOT real_math3d_dir STREQUAL "")
  add_library(math3d_probe_real OBJECT firmware/differential/math3d_probe.c)
  # SYSTEM: the release's header is not held to crazysim's warnings.
  target_include_directories(math3d_probe_real SYSTEM PRIVATE ${real_math3d_dir})
  target_compile_definitions(math3d_probe_real PRIVATE M3D_PREFIX=real_)
  target_compile_options(math3d_probe_real PRIVATE -fno-strict-aliasing)
  target_link_libraries(firmware_differential_tests PRIVATE math3d_probe_real)
  target_compile_definitions(firmware_differential_tests PRIVATE CRAZYSIM_REAL_MATH3D=1)
endif()
gtest_discover_tests(firmware_differential_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT
  "CRAZYSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};CRAZYSIM_CACHE_DIR=${PROJECT_BINARY_DIR}/app_cache")

# Scenario-level tests: every suite file must give its declared verdict.
file(GLOB_RECURSE CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
foreach(t ${CLI_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DCRAZYSIM=$<TARGET_FILE:crazysim> -DSRC=${PROJECT_SOURCE_DIR}
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${t})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT_MODIFICATION "${CRAZYSIM_NO_CI_SHARD}")
endforeach()

# Without the vendored crazyflie-firmware release its part of the test says SKIP.
set_tests_properties(cli.firmware_build cli.firmware_toc cli.firmware_flight cli.firmware_diff
  cli.firmware_app cli.firmware_decks PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: "
  TIMEOUT 600)

# The libFuzzer targets build their own clang build (tests/fuzz).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/tests.cmake)

# The documentation's examples and the teaching labs, run through the program as a reader
# does (tests/docs/): they need the crazysim executable, not a library.
file(GLOB DOCS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/docs/*_test.cpp)
add_executable(docs_tests ${DOCS_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/docs/markdown.cpp)
target_link_libraries(docs_tests PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(docs_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(docs_tests PRIVATE CRAZYSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CRAZYSIM_BINARY="$<TARGET_FILE:crazysim>" BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(docs_tests crazysim)
gtest_discover_tests(docs_tests DISCOVERY_TIMEOUT 60)

# The layering check fails where it should: a tree with a wrong-way include, an include of
# no module, a folder without a row and a CMake declaration that disagrees with the table.
add_test(NAME cli.layering_catches_wrong_way
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/cli/data/layering
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/layering.cmake)
set_tests_properties(cli.layering_catches_wrong_way PROPERTIES PASS_REGULAR_EXPRESSION
  "runtime/stray/: a runtime folder without a row.*runtime/high/b.h:6: includes runtime/ghost/c.h, which is in no module.*runtime/low/a.h:4: wrong-way include: runtime/low does not use runtime/high.*runtime/low USES \"runtime/high\" but the table says \"\"")

# The stock cflib (vendored outside the repository, see docs/clients.md) against
# `crazysim serve`: skipped (77) when the vendor directory or Debian's python3 is missing.
set(CRAZYSIM_VENDOR_DIR "${PROJECT_SOURCE_DIR}/../shared/vendor" CACHE PATH
    "Directory holding the vendored cflib (cflib/ and cflib-shim/) for the client tests")
find_program(CRAZYSIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(CRAZYSIM_PYTHON3)
  file(GLOB CFLIB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cflib/*.py)
  list(FILTER CFLIB_TESTS EXCLUDE REGEX "cflib_harness\\.py$")
  foreach(t ${CFLIB_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME cflib.${name}
      COMMAND ${CRAZYSIM_PYTHON3} ${t} --crazysim $<TARGET_FILE:crazysim>
              --vendor ${CRAZYSIM_VENDOR_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/cflib/${name})
    set_tests_properties(cflib.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  endforeach()
endif()
# The editors' grammars and the language server's vocabulary know every keyword, signal,
# command and unit of dsl/ (tests/editors/grammar_check.py: the lists read from the source).
if(CRAZYSIM_PYTHON3)
  add_test(NAME editors.grammar
    COMMAND ${CRAZYSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/editors/grammar_check.py ${PROJECT_SOURCE_DIR})
endif()
# The same grammar in VS Code's own engine (vscode-tmgrammar-test from npm; SKIP without it).
add_test(NAME editors.tmgrammar
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DCACHE=${PROJECT_BINARY_DIR}/npm_cache
          -P ${CMAKE_CURRENT_SOURCE_DIR}/editors/tmgrammar.cmake)
set_tests_properties(editors.tmgrammar PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: " TIMEOUT 600)
# Lab 10 (tutorials/lab10-cflib) flies the stock cflib through serve: the docs tests run it
# with this Python and vendored copy, and skip it (saying why) without them.
set(DOCS_PYTHON3 "")
if(CRAZYSIM_PYTHON3)
  set(DOCS_PYTHON3 "${CRAZYSIM_PYTHON3}")
endif()
target_compile_definitions(docs_tests PRIVATE CRAZYSIM_VENDOR_DIR="${CRAZYSIM_VENDOR_DIR}"
  CRAZYSIM_PYTHON3="${DOCS_PYTHON3}")

# The firmware platform layer's C sources on their own (tests/firmware/platform): the
# CMSIS-DSP functions, the kernel objects, a placeholder's abort. The rest of the layer
# only links against a checkout (cli.firmware_toc).
add_executable(firmware_platform_test firmware/platform/platform_test.c
  ${PROJECT_SOURCE_DIR}/firmware/sdk/platform/src/fw_dsp.c
  ${PROJECT_SOURCE_DIR}/firmware/sdk/platform/src/fw_kernel.c
  ${PROJECT_SOURCE_DIR}/firmware/sdk/platform/src/fw_sched.c
  ${PROJECT_SOURCE_DIR}/firmware/sdk/platform/src/fw_placeholders.c)
target_compile_definitions(firmware_platform_test PRIVATE CRAZYSIM_FIRMWARE=1)
target_include_directories(firmware_platform_test PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/firmware/platform ${PROJECT_SOURCE_DIR}/firmware/sdk/platform/src
  ${PROJECT_SOURCE_DIR}/firmware/sdk/platform/include ${CRAZYSIM_SDK_INCLUDE_DIR})
target_link_libraries(firmware_platform_test PRIVATE m)
add_test(NAME firmware.platform COMMAND firmware_platform_test)

# Shared objects the firmware module's loader is tested on (tests/runtime/fwbuild/
# module_loader_test.cpp), linked as runtime/fwbuild links a checkout's module.
foreach(probe loader_probe loader_undefined)
  add_library(${probe} MODULE runtime/fwbuild/data/${probe}.c)
  set_target_properties(${probe} PROPERTIES PREFIX "" C_VISIBILITY_PRESET default)
  target_link_options(${probe} PRIVATE -Wl,-Bsymbolic)
  target_link_libraries(${probe} PRIVATE m)
  add_dependencies(runtime_tests ${probe})
endforeach()
target_compile_definitions(runtime_tests PRIVATE
  CRAZYSIM_LOADER_PROBE="$<TARGET_FILE:loader_probe>"
  CRAZYSIM_LOADER_UNDEFINED="$<TARGET_FILE:loader_undefined>")
