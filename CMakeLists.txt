# crazysim: lock-stepped, deterministic simulator for Crazyflie fleets.
cmake_minimum_required(VERSION 3.25)
project(crazysim VERSION 0.1.0 LANGUAGES C CXX)
set(CMAKE_C_STANDARD 11)

# Debian's Simbody 3.7 headers do not compile as C++20 with g++ 12 (docs/architecture.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's libsimbody is built without NDEBUG and changes its object layout with it:
# a translation unit compiled with -DNDEBUG crashes in realizeTopology(). Drop NDEBUG
# from every build type, for every file, so the one-definition rule holds.
foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
  string(REPLACE "-DNDEBUG" "" CMAKE_C_FLAGS_${cfg} "${CMAKE_C_FLAGS_${cfg}}")
endforeach()

option(CRAZYSIM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(NLopt REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(benchmark QUIET)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# A warning is an error by default, so that every build (each engineer's, CI's) keeps the
# tree at zero warnings on GCC 12 and clang 14. -DCRAZYSIM_WERROR=OFF to look past them.
option(CRAZYSIM_WERROR "Treat compiler warnings as errors" ON)
if(CRAZYSIM_WERROR)
  add_compile_options(-Werror)
endif()

# Layers: firmware and dsl depend on nothing of the project; runtime on both.
add_subdirectory(firmware)
add_subdirectory(dsl)
add_subdirectory(runtime)
add_subdirectory(examples)

enable_testing()
add_subdirectory(tests)
