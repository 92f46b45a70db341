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
find_package(pugixml REQUIRED)  # the JUnit report (runtime/report/junit_report.cpp)
find_package(benchmark QUIET)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# A warning is an error by default, so that every build (each engineer's, CI's) keeps the
# tree at zero warnings on GCC 12 and clang 14. -DCRAZYSIM_WERROR=OFF to look past them.
option(CRAZYSIM_WERROR "Treat compiler warnings as errors" ON)
if(CRAZYSIM_WERROR)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)

# Layers: firmware and dsl depend on nothing of the project; runtime on both.
add_subdirectory(firmware)
add_subdirectory(dsl)
add_subdirectory(runtime)
add_subdirectory(examples)

# `cmake --install build --prefix P`: P/bin/crazysim, the SDK in P/share/crazysim/sdk, the
# client library and a CMake package (find_package(crazysim) -> crazysim::client).
# `cpack -G DEB` (in build/) makes a Debian package of the same.
include(CMakePackageConfigHelpers)
set(CRAZYSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/crazysim)
install(EXPORT crazysimTargets NAMESPACE crazysim:: DESTINATION ${CRAZYSIM_CMAKE_DIR}
  COMPONENT dev)
file(WRITE ${PROJECT_BINARY_DIR}/crazysimConfig.cmake.in [[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(nlohmann_json)
include("${CMAKE_CURRENT_LIST_DIR}/crazysimTargets.cmake")
set_and_check(crazysim_SDK_DIR "@PACKAGE_CMAKE_INSTALL_DATADIR@/crazysim/sdk")
set(crazysim_EXECUTABLE "${PACKAGE_PREFIX_DIR}/@CMAKE_INSTALL_BINDIR@/crazysim")
check_required_components(crazysim)
]])
configure_package_config_file(${PROJECT_BINARY_DIR}/crazysimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/crazysimConfig.cmake INSTALL_DESTINATION ${CRAZYSIM_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/crazysimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/crazysimConfig.cmake
  ${PROJECT_BINARY_DIR}/crazysimConfigVersion.cmake DESTINATION ${CRAZYSIM_CMAKE_DIR}
  COMPONENT dev)

# `cmake --install` and `cpack` package what is built and never build themselves: a test
# that packages (cli.install) must not relink the tree's test programs while other tests
# run them.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

# Two Debian packages, as a distribution splits a tool from its development files:
# crazysim (the program, its SDK for apps, the manual page, shell completions) and
# crazysim-dev (the C++ client library, the firmware's headers and the CMake package),
# each with Debian's copyright file naming the licence.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME crazysim)
set(CPACK_PACKAGE_VENDOR "crazysim")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Lock-stepped, deterministic simulator for Crazyflie fleets")
set(CPACK_PACKAGE_CONTACT "crazysim maintainers <crazysim@localhost>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# The program: its shared-library dependencies (Simbody, NLopt, fmt...) by dpkg-shlibdeps;
# apps and checkouts need a C compiler at run time.
set(CPACK_DEBIAN_MAIN_PACKAGE_NAME crazysim)
set(CPACK_DEBIAN_MAIN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_MAIN_PACKAGE_DEPENDS "gcc | c-compiler")
set(CPACK_DEBIAN_MAIN_DESCRIPTION "Lock-stepped, deterministic simulator for Crazyflie fleets
 crazysim flies scenario files of Crazyflie drones, their radio, ground station and
 expectations, and answers pass or fail with margins; cflib connects to it as to real
 drones.")
# The development files: the client library's package needs nlohmann-json at find time.
set(CPACK_DEBIAN_DEV_PACKAGE_NAME crazysim-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "crazysim (= ${PROJECT_VERSION}), nlohmann-json3-dev, g++ | c++-compiler")
set(CPACK_DEBIAN_DEV_DESCRIPTION "crazysim's C++ client library and CMake package
 The client (cflib's connection sequence, params, logs and high-level commander over UDP)
 as crazysim::client for find_package(crazysim), with the firmware headers it needs.")
include(CPack)
cpack_add_component_group(main)
cpack_add_component_group(dev)
cpack_add_component(runtime GROUP main)
cpack_add_component(sdk GROUP main)
cpack_add_component(dev GROUP dev)
# Debian's copyright file in each package (machine-readable, DEP-5), naming the licence.
file(WRITE ${PROJECT_BINARY_DIR}/copyright
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: crazysim
Source: the crazysim source tree (README.md)

Files: *
Copyright: 2026 the crazysim authors
License: Apache-2.0
 Licensed under the Apache License, Version 2.0 (the \"License\"); you may not use
 this software except in compliance with the License. Unless required by applicable
 law or agreed to in writing, software distributed under the License is distributed on
 an \"AS IS\" BASIS, WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or
 implied. See the License for the specific language governing permissions and
 limitations under the License.
 .
 On Debian systems, the full text of the Apache License, Version 2.0 is in
 /usr/share/common-licenses/Apache-2.0.
")
foreach(pkg crazysim crazysim-dev)
  if(pkg STREQUAL "crazysim")
    set(component runtime)
  else()
    set(component dev)
  endif()
  install(FILES ${PROJECT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${pkg}
    COMPONENT ${component})
endforeach()

enable_testing()
add_subdirectory(tests)
