# A small clang build of dsl/ and its libFuzzer target, separate from the main (g++) build.
# Driven by run_fuzz.cmake; configure with CMAKE_CXX_COMPILER=clang++-14.
cmake_minimum_required(VERSION 3.25)
project(crazysim_dsl_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_BUILD_TYPE "" CACHE STRING "" FORCE)  # no NDEBUG, flags below only

get_filename_component(CRAZYSIM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
file(GLOB DSL_SOURCES CONFIGURE_DEPENDS ${CRAZYSIM_ROOT}/dsl/*.cpp)

add_library(dsl_fuzz_lib STATIC ${DSL_SOURCES})
# One translation unit per few files: the sanitizer build is mostly header parsing.
set_target_properties(dsl_fuzz_lib PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_include_directories(dsl_fuzz_lib PUBLIC ${CRAZYSIM_ROOT})
target_compile_options(dsl_fuzz_lib PUBLIC -O1 -g0 -fsanitize=address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(dsl_fuzz_lib PRIVATE -fsanitize=fuzzer-no-link)

add_executable(fuzz_frontend fuzz_frontend.cpp)
target_link_libraries(fuzz_frontend PRIVATE dsl_fuzz_lib)
target_compile_options(fuzz_frontend PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_frontend PRIVATE -fsanitize=fuzzer,address,undefined)
