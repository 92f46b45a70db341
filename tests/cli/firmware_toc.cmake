# `crazysim firmware toc`: the vendored release (../shared/vendor/crazyflie-firmware, or
# /work/shared/vendor/...) links into firmware.so and its own param and log tables are
# read from it, then compared with tests/firmware/data/firmware_toc_{params,logs}.tsv (the
# TOC crazysim's re-implementation claims to match). Every name both have must have the
# same type and, for params, the same flags. Every difference must be explained:
# - a listed name the build lacks comes from a source the build does not compile (a deck
#   or chip driver, a module off in cf2_defconfig, a file the release's Kbuild no longer
#   lists): the manifest does not list it as compiled;
# - a name only the build has is in firmware_toc_extras.tsv (served by crazysim, outside
#   the list) or in a module the re-implementation leaves out (collision avoidance, the
#   external receiver) or is one of lighthouse's LOG_ADD_DEBUG variables (registered unless
#   CONFIG_DEBUG_LOG_ENABLE is set, so in the default build) or one of the real BMI088
#   driver's raw and variance logs (gyro.xRaw..zVariance) that the platform's simulated
#   driver registers as the real one does and the re-implementation does not serve; or
#   is in flowdeck_v1v2.c's `motion` group (the flow deck's driver, compiled since the
#   platform simulates its chips; the list lacks the group and the re-implementation does
#   not serve it);
# - a log flag: the list has none, the real tables mark LOG_CORE and LOG_BY_FUNCTION.
# The counts are printed. Without the vendored release the test is skipped with a message.
set(dir ${OUT_DIR}/firmware_toc)
file(REMOVE_RECURSE ${dir})
set(ENV{CRAZYSIM_CACHE_DIR} ${dir}/cache)

include(${SRC}/tests/support/vendored_release.cmake)
require_vendored_release("no vendored crazyflie-firmware release (../shared/vendor/crazyflie-firmware); the real checkout's TOC is not read")

execute_process(COMMAND ${CRAZYSIM} firmware build ${vendor} -j 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "linked ([^ ]+/firmware\\.so) \\(")
  message(FATAL_ERROR "the vendored release does not link: exit ${rc}\n${out}\n${err}")
endif()
set(module ${CMAKE_MATCH_1})
get_filename_component(build_dir ${module} DIRECTORY)
file(STRINGS ${build_dir}/manifest.txt manifest)
set(compiled_sources "")
foreach(line IN LISTS manifest)
  if(line MATCHES "^compiled\t([^\t]+)")
    list(APPEND compiled_sources ${CMAKE_MATCH_1})
  endif()
endforeach()

execute_process(COMMAND ${CRAZYSIM} firmware toc ${vendor}
                RESULT_VARIABLE rc OUTPUT_VARIABLE toc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware toc: exit ${rc}\n${toc}\n${err}")
endif()
string(REPLACE "\n" ";" toc_lines "${toc}")
set(real_param "")
set(real_log "")
foreach(line IN LISTS toc_lines)
  if(line STREQUAL "")
    continue()
  endif()
  string(REPLACE "\t" ";" f "${line}")
  list(GET f 0 kind)
  list(GET f 1 name)
  list(GET f 2 type)
  list(GET f 3 flags)
  list(APPEND real_${kind} ${name})
  set(real_${kind}_${name} "${type}|${flags}")
endforeach()

set(extras "")
file(STRINGS ${SRC}/tests/firmware/data/firmware_toc_extras.tsv extra_lines REGEX "^[^#]")
foreach(line IN LISTS extra_lines)
  string(REGEX REPLACE "\t.*" "" name "${line}")
  list(APPEND extras ${name})
endforeach()

set(problems "")
set(report "")
foreach(kind param log)
  file(STRINGS ${SRC}/tests/firmware/data/firmware_toc_${kind}s.tsv lines REGEX "^[^#]")
  set(listed "")
  set(both 0)
  set(types 0)
  set(flags 0)
  set(missing 0)
  set(flag_diffs 0)
  foreach(line IN LISTS lines)
    string(REPLACE "\t" ";" f "${line}")
    list(GET f 0 name)
    list(GET f 1 type)
    list(GET f 2 flag)
    list(GET f 3 source)
    list(APPEND listed ${name})
    if(NOT DEFINED real_${kind}_${name})
      math(EXPR missing "${missing} + 1")
      list(FIND compiled_sources ${source} at)
      if(NOT at EQUAL -1)
        string(APPEND problems "${kind} ${name}: listed (${source}) but not in the build, and that source is compiled\n")
      endif()
      continue()
    endif()
    math(EXPR both "${both} + 1")
    string(REPLACE "|" ";" rf "${real_${kind}_${name}}")
    list(GET rf 0 rtype)
    list(GET rf 1 rflag)
    if(rtype STREQUAL type)
      math(EXPR types "${types} + 1")
    else()
      string(APPEND problems "${kind} ${name}: type ${rtype} in the build, ${type} listed\n")
    endif()
    if(rflag STREQUAL flag)
      math(EXPR flags "${flags} + 1")
    elseif(kind STREQUAL "log" AND flag STREQUAL "-" AND rflag MATCHES "^(core|by-function)$")
      math(EXPR flag_diffs "${flag_diffs} + 1")
    else()
      string(APPEND problems "${kind} ${name}: flags ${rflag} in the build, ${flag} listed\n")
    endif()
  endforeach()
  set(only 0)
  foreach(name IN LISTS real_${kind})
    list(FIND listed ${name} at)
    if(NOT at EQUAL -1)
      continue()
    endif()
    math(EXPR only "${only} + 1")
    list(FIND extras ${name} at)
    if(NOT at EQUAL -1 OR name MATCHES "^(colAv|extrx|extrx_raw)\\." OR
       name MATCHES "^gyro\\.[xyz](Raw|Variance)$" OR name MATCHES "^motion\\." OR
       name MATCHES "^lighthouse\\.(angle[01][xy]_[123]|width[0-3]|disProb)$")
      continue()
    endif()
    string(APPEND problems "${kind} ${name}: in the build, neither listed nor explained\n")
  endforeach()
  list(LENGTH real_${kind} n_real)
  list(LENGTH listed n_listed)
  string(APPEND report "${kind}s: ${n_real} in the build, ${n_listed} listed, ${both} in both "
         "(${types} same type, ${flags} same flags, ${flag_diffs} log flags the list lacks), "
         "${missing} listed only (sources not compiled), ${only} in the build only\n")
endforeach()
message("${report}")
if(NOT problems STREQUAL "")
  message(FATAL_ERROR "unexplained differences:\n${problems}")
endif()

execute_process(COMMAND ${CRAZYSIM} firmware toc ${vendor} --params --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
string(JSON n_json LENGTH "${json}" params)
list(LENGTH real_param n_real)
string(JSON has_logs ERROR_VARIABLE no_logs GET "${json}" logs)
if(NOT rc EQUAL 0 OR NOT n_json EQUAL n_real OR no_logs STREQUAL "NOTFOUND")
  message(FATAL_ERROR "--params --json: exit ${rc}, ${n_json} params (${n_real} expected), logs: ${no_logs}\n${err}")
endif()
