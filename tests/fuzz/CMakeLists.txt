# The libFuzzer targets, a clang build of its own (separate from the main g++ build, never
# part of `cmake --build build`): CTest configures and builds it (tests/fuzz/tests.cmake),
# `bash .ci/fuzz` does the same by hand. Every library is built from the project's sources
# with AddressSanitizer, UBSan and libFuzzer's coverage; configure with
# CMAKE_CXX_COMPILER=clang++-14.
cmake_minimum_required(VERSION 3.25)
project(crazysim_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_BUILD_TYPE "" CACHE STRING "" FORCE)  # no NDEBUG, flags below only

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
# Line tables only: a crash's stack names file:line, the build stays small.
add_compile_options(-O1 -gline-tables-only ${SANITIZE})
add_link_options(${SANITIZE})

function(fuzz_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${ROOT})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link)
  # One translation unit per few files: an instrumented build is mostly header parsing.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
endfunction()

file(GLOB DSL_SOURCES CONFIGURE_DEPENDS ${ROOT}/dsl/*.cpp)
fuzz_library(fuzz_dsl ${DSL_SOURCES})

# The flight stack without the app SDK (apps are not fuzzed here).
file(GLOB_RECURSE FIRMWARE_SOURCES CONFIGURE_DEPENDS ${ROOT}/firmware/*.cpp)
list(FILTER FIRMWARE_SOURCES EXCLUDE REGEX "/firmware/sdk/")
fuzz_library(fuzz_firmware ${FIRMWARE_SOURCES} ${ROOT}/runtime/client/packets.cpp)
# Its files share file-local names (kPredictionPeriodMs...): one unit each.
set_target_properties(fuzz_firmware PROPERTIES UNITY_BUILD OFF)

# The report readers and writers `merge` runs, the timing file of `check --durations`.
fuzz_library(fuzz_reports
  ${ROOT}/runtime/report/json_report.cpp ${ROOT}/runtime/report/junit_report.cpp
  ${ROOT}/runtime/report/run_order.cpp ${ROOT}/runtime/report/seed_statistics.cpp
  ${ROOT}/runtime/report/markup.cpp ${ROOT}/runtime/report/suite_outcome.cpp
  ${ROOT}/runtime/report/verdict_text.cpp ${ROOT}/runtime/monitor/expectation_result.cpp
  ${ROOT}/runtime/cli/shard_durations.cpp ${ROOT}/runtime/sim/run_result.cpp)
target_compile_definitions(fuzz_reports PUBLIC CRAZYSIM_VERSION="fuzz")
target_link_libraries(fuzz_reports PUBLIC fuzz_dsl nlohmann_json::nlohmann_json fmt::fmt
  pugixml::pugixml)

fuzz_library(fuzz_build_files ${ROOT}/runtime/apps/app_config.cpp
  ${ROOT}/runtime/fwbuild/kconfig.cpp)

function(fuzz_target name source lib)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${lib})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fuzz_target(fuzz_frontend ${ROOT}/tests/dsl/fuzz/fuzz_frontend.cpp fuzz_dsl)
fuzz_target(fuzz_json_readers ${ROOT}/tests/runtime/fuzz/fuzz_json_readers.cpp fuzz_reports)
fuzz_target(fuzz_app_config ${ROOT}/tests/runtime/fuzz/fuzz_app_config.cpp fuzz_build_files)
fuzz_target(fuzz_kconfig ${ROOT}/tests/runtime/fuzz/fuzz_kconfig.cpp fuzz_build_files)

# The CRTP services, one target per service (its ports), and one over every port. The
# same source; FUZZ_PORTS picks the ports a packet's header is sent to.
set(CRTP_TARGETS all=-1 log=5 param=2 commander=3,7 hlc=8,4 localization=6 mem=4
    platform=13,15,9,0)
foreach(t ${CRTP_TARGETS})
  string(REPLACE "=" ";" kv ${t})
  list(GET kv 0 service)
  list(GET kv 1 ports)
  fuzz_target(fuzz_crtp_${service} ${ROOT}/tests/firmware/fuzz/fuzz_crtp.cpp fuzz_firmware)
  target_compile_definitions(fuzz_crtp_${service} PRIVATE "FUZZ_PORTS=${ports}")
endforeach()
