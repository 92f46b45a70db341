# `cmake --install` and CPack: the installed program finds its SDK without the source tree
# and builds an app against it; a user's project finds the package and links the client
# library; the .deb holds the same files and names its library dependencies.
set(build "${OUT_DIR}/..")
set(work "${OUT_DIR}/install_test")
set(prefix "${work}/prefix")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${build}" --prefix "${prefix}")
foreach(f bin/crazysim share/crazysim/sdk/include/controller.h
          share/crazysim/sdk/include/stabilizer_types.h share/crazysim/sdk/src/crazysim_app_glue.c
          include/crazysim/runtime/client/crazyflie.h include/crazysim/firmware/crtp.h
          lib/cmake/crazysim/crazysimConfig.cmake lib/cmake/crazysim/crazysimTargets.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# The installed program, run from outside the tree, uses the installed SDK.
run(${CMAKE_COMMAND} -E env --unset=CRAZYSIM_SDK_DIR "${prefix}/bin/crazysim" app sdk)
string(STRIP "${out}" sdk)
if(NOT sdk STREQUAL "${prefix}/share/crazysim/sdk/include")
  message(FATAL_ERROR "the installed crazysim uses the SDK at '${sdk}', not the installed one")
endif()
file(COPY "${SRC}/examples/apps/hello_world" DESTINATION "${work}")
run(${CMAKE_COMMAND} -E env --unset=CRAZYSIM_SDK_DIR CRAZYSIM_CACHE_DIR=${work}/cache
    "${prefix}/bin/crazysim" app build "${work}/hello_world")

# A user's project: find_package(crazysim) and crazysim::client, compiled and linked with
# the flags the package was built with (a sanitizer build's library needs its runtime).
load_cache("${build}" READ_WITH_PREFIX built_ CMAKE_CXX_FLAGS CMAKE_EXE_LINKER_FLAGS)
run(${CMAKE_COMMAND} -S "${SRC}/tests/cli/data/install_consumer" -B "${work}/consumer"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_CXX_FLAGS=${built_CMAKE_CXX_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${built_CMAKE_EXE_LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build "${work}/consumer")
run("${work}/consumer/consumer")
if(NOT out MATCHES "^no drone: ")
  message(FATAL_ERROR "the consumer said: ${out}")
endif()
file(READ "${work}/consumer/package_paths.txt" paths)
if(NOT paths MATCHES "sdk=${prefix}/share/crazysim/sdk\n")
  message(FATAL_ERROR "crazysim_SDK_DIR is wrong: ${paths}")
endif()

# The Debian package.
find_program(dpkg_deb dpkg-deb)
if(NOT dpkg_deb)
  message(STATUS "no dpkg-deb: the .deb is not checked")
  return()
endif()
run(cpack -G DEB --config "${build}/CPackConfig.cmake" -B "${work}/deb")
file(GLOB debs "${work}/deb/*.deb")
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "cpack made ${n} .deb files: ${debs}")
endif()
run(${dpkg_deb} -c ${debs})
foreach(f ./usr/bin/crazysim ./usr/share/crazysim/sdk/include/controller.h
          ./usr/lib/cmake/crazysim/crazysimConfig.cmake)
  string(FIND "${out}" "${f}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the .deb lacks ${f}:\n${out}")
  endif()
endforeach()
run(${dpkg_deb} -f ${debs} Depends)
if(NOT out MATCHES "libsimbody")
  message(FATAL_ERROR "the .deb's Depends does not name Simbody: ${out}")
endif()
