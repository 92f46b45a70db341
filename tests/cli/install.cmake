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
file(GLOB main_deb "${work}/deb/crazysim_*.deb")
file(GLOB dev_deb "${work}/deb/crazysim-dev_*.deb")
if(NOT n EQUAL 2 OR NOT main_deb OR NOT dev_deb)
  message(FATAL_ERROR "cpack made ${n} .deb files, not crazysim and crazysim-dev: ${debs}")
endif()

# What each holds: the program, its SDK, manual page, completions and copyright in
# crazysim; the client library, headers and CMake package in crazysim-dev; every header
# under usr/include/crazysim, every library named crazysim.
function(contents deb out_var)
  execute_process(COMMAND ${dpkg_deb} -c ${deb} OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb -c ${deb}: exit ${rc}")
  endif()
  set(${out_var} "${listing}" PARENT_SCOPE)
endfunction()
contents(${main_deb} main_files)
contents(${dev_deb} dev_files)
foreach(f ./usr/bin/crazysim ./usr/share/crazysim/sdk/include/controller.h
          ./usr/share/man/man1/crazysim.1.gz ./usr/share/bash-completion/completions/crazysim
          ./usr/share/zsh/vendor-completions/_crazysim ./usr/share/doc/crazysim/copyright)
  string(FIND "${main_files}" "${f}" at)
  if(at LESS 0)
    message(FATAL_ERROR "crazysim's .deb lacks ${f}:\n${main_files}")
  endif()
endforeach()
foreach(f ./usr/lib/cmake/crazysim/crazysimConfig.cmake ./usr/lib/libcrazysim_client.a
          ./usr/lib/libcrazysim_firmware.a ./usr/include/crazysim/runtime/client/crazyflie.h
          ./usr/share/doc/crazysim-dev/copyright)
  string(FIND "${dev_files}" "${f}" at)
  if(at LESS 0)
    message(FATAL_ERROR "crazysim-dev's .deb lacks ${f}:\n${dev_files}")
  endif()
endforeach()
foreach(listing IN ITEMS "${main_files}" "${dev_files}")
  string(REGEX MATCHALL "\\./usr/include/[^ \n]*" headers "${listing}")
  foreach(h IN LISTS headers)
    if(NOT h MATCHES "^\\./usr/include/(crazysim/.*)?$")
      message(FATAL_ERROR "a header outside usr/include/crazysim: ${h}")
    endif()
  endforeach()
  string(REGEX MATCHALL "\\./usr/lib/[^/ \n]+\\.(a|so)" libs "${listing}")
  foreach(l IN LISTS libs)
    if(NOT l MATCHES "/libcrazysim_")
      message(FATAL_ERROR "a library with a generic name: ${l}")
    endif()
  endforeach()
endforeach()
string(FIND "${main_files}" "./usr/include/" at)
if(NOT at LESS 0)
  message(FATAL_ERROR "the program's package holds development headers")
endif()

# Their dependencies: the program's from its shared libraries plus a C compiler; the
# development package's on the program (this version), nlohmann-json and a C++ compiler.
# Every alternative group names a package this Debian has installed (the fresh machine's
# .ci/setup installed the build's own), so `dpkg -i` of both would succeed here.
run(${dpkg_deb} -f ${main_deb} Depends)
set(main_depends "${out}")
if(NOT main_depends MATCHES "libsimbody" OR NOT main_depends MATCHES "gcc \\| c-compiler")
  message(FATAL_ERROR "crazysim's Depends: ${main_depends}")
endif()
run(${CRAZYSIM} --version)
string(REGEX REPLACE "^crazysim ([^ \n]+).*" "\\1" CRAZYSIM_VERSION "${out}")
run(${dpkg_deb} -f ${dev_deb} Depends)
set(dev_depends "${out}")
if(NOT dev_depends MATCHES "crazysim \\(= ${CRAZYSIM_VERSION}\\)" OR
   NOT dev_depends MATCHES "nlohmann-json3-dev")
  message(FATAL_ERROR "crazysim-dev's Depends: ${dev_depends}")
endif()
foreach(depends IN ITEMS "${main_depends}" "${dev_depends}")
  string(STRIP "${depends}" depends)
  string(REPLACE ", " ";" groups "${depends}")
  foreach(group IN LISTS groups)
    string(REPLACE " | " ";" alternatives "${group}")
    set(found FALSE)
    foreach(alt IN LISTS alternatives)
      string(REGEX REPLACE " .*" "" pkg "${alt}")
      if(pkg STREQUAL "crazysim")
        set(found TRUE)  # the other package of the pair
      else()
        execute_process(COMMAND dpkg-query -W -f=\${Status} ${pkg} OUTPUT_VARIABLE st
                        ERROR_QUIET)
        if(st MATCHES "install ok installed")
          set(found TRUE)
        endif()
      endif()
    endforeach()
    if(NOT found)
      message(FATAL_ERROR "no package of '${group}' is installed on this Debian")
    endif()
  endforeach()
endforeach()

# Unpacked into a scratch root (dpkg -x: what dpkg -i installs, without the database),
# the program flies a scenario and builds an app with the packaged SDK, and a user's
# project builds against the packaged client library.
set(root "${work}/root")
run(${dpkg_deb} -x ${main_deb} ${root})
run(${dpkg_deb} -x ${dev_deb} ${root})
run(${CMAKE_COMMAND} -E env --unset=CRAZYSIM_SDK_DIR CRAZYSIM_CACHE_DIR=${work}/cache2
    "${root}/usr/bin/crazysim" check "${SRC}/scenarios/show.scn")
if(NOT out MATCHES "PASS")
  message(FATAL_ERROR "the packaged crazysim on show.scn: ${out}")
endif()
run(${CMAKE_COMMAND} -E env --unset=CRAZYSIM_SDK_DIR "${root}/usr/bin/crazysim" app sdk)
string(STRIP "${out}" sdk)
if(NOT sdk STREQUAL "${root}/usr/share/crazysim/sdk/include")
  message(FATAL_ERROR "the packaged crazysim uses the SDK at '${sdk}'")
endif()
run(${CMAKE_COMMAND} -E env --unset=CRAZYSIM_SDK_DIR CRAZYSIM_CACHE_DIR=${work}/cache2
    "${root}/usr/bin/crazysim" app build "${work}/hello_world")
run(${CMAKE_COMMAND} -S "${SRC}/tests/cli/data/install_consumer" -B "${work}/consumer_deb"
    -DCMAKE_PREFIX_PATH=${root}/usr -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_CXX_FLAGS=${built_CMAKE_CXX_FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${built_CMAKE_EXE_LINKER_FLAGS}")
run(${CMAKE_COMMAND} --build "${work}/consumer_deb")
run("${work}/consumer_deb/consumer")
if(NOT out MATCHES "^no drone: ")
  message(FATAL_ERROR "the consumer built against the .deb said: ${out}")
endif()
