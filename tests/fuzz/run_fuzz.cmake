# Runs one libFuzzer target for a bounded time from a fixed seed, over a fresh copy of its
# seed corpus (so that every CI run starts from the same inputs). Fails when the fuzzer
# finds a crash, a hang (an input over TIMEOUT s), a leak, a sanitizer report or a broken
# invariant; prints the executions and the coverage it reached.
#   cmake -DSRC=<source dir> -DBUILD=<fuzz build dir> -DFUZZER=fuzz_x -DSECONDS=S
#         [-DCORPUS=<dir kept between runs>] [-DTIMEOUT=s] -P run_fuzz.cmake
# The seeds, by target: the CRTP targets write theirs (tests/firmware/fuzz/crtp_seeds.h);
# the front end takes every scenario of the repository; the JSON readers every JSON file
# of tests/; the app-config target every app folder of the repository (app-config, 0x01,
# Kbuild, 0x01, src/Kbuild); Kconfig its committed seeds (tests/runtime/fuzz/kconfig_seeds).
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 25)
endif()
set(exe ${BUILD}/${FUZZER})
if(NOT EXISTS ${exe})
  message(FATAL_ERROR "${exe} is not built (the fuzz.build test builds it)")
endif()
set(work ${BUILD}/run/${FUZZER})
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/seeds)
set(seeds ${work}/seeds)
set(max_len 2048)
if(FUZZER MATCHES "^fuzz_crtp_")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env CRAZYSIM_FUZZ_WRITE_SEEDS=${seeds} ${exe}
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${FUZZER} could not write its seeds (${rc})")
  endif()
elseif(FUZZER STREQUAL "fuzz_frontend")
  set(max_len 4096)
  file(GLOB_RECURSE files ${SRC}/scenarios/*.scn ${SRC}/tutorials/*.scn
       ${SRC}/tests/dsl/golden/*.scn ${SRC}/examples/*.scn)
  foreach(f ${files})
    file(COPY ${f} DESTINATION ${seeds})
  endforeach()
  file(WRITE ${seeds}/tiny.scn "drone cf1 at (0, 0, 0) m\nat 1 s: cf1.takeoff(height: 1 m)\n")
elseif(FUZZER STREQUAL "fuzz_json_readers")
  set(max_len 8192)
  file(GLOB_RECURSE files ${SRC}/tests/*.json)
  foreach(f ${files})
    file(COPY ${f} DESTINATION ${seeds})
  endforeach()
  file(WRITE ${seeds}/durations.json
       "{\"schema\": 1, \"crazysim\": \"0.1.0\", \"durations_s\": {\"a.scn\": 1.5, \"b/c.scn\": 0.25}}\n")
elseif(FUZZER STREQUAL "fuzz_app_config")
  string(ASCII 1 sep)
  file(GLOB_RECURSE configs ${SRC}/examples/*/app-config ${SRC}/tutorials/*/app-config
       ${SRC}/tests/runtime/apps/*/app-config)
  set(n 0)
  foreach(c ${configs})
    get_filename_component(dir ${c} DIRECTORY)
    file(READ ${c} text)
    set(kbuild "")
    set(src_kbuild "")
    if(EXISTS ${dir}/Kbuild)
      file(READ ${dir}/Kbuild kbuild)
    endif()
    if(EXISTS ${dir}/src/Kbuild)
      file(READ ${dir}/src/Kbuild src_kbuild)
    endif()
    math(EXPR n "${n} + 1")
    file(WRITE ${seeds}/app_${n} "${text}${sep}${kbuild}${sep}${src_kbuild}")
  endforeach()
else()
  set(max_len 4096)
  file(GLOB files ${SRC}/tests/runtime/fuzz/kconfig_seeds/*)
  foreach(f ${files})
    file(COPY ${f} DESTINATION ${seeds})
  endforeach()
endif()
file(GLOB seed_files ${seeds}/*)
list(LENGTH seed_files seed_count)
if(seed_count EQUAL 0)
  message(FATAL_ERROR "${FUZZER}: no seeds")
endif()

# The corpus the run grows: a fresh one (CI) or the caller's, kept between runs (by hand).
if(DEFINED CORPUS)
  set(corpus ${CORPUS})
else()
  set(corpus ${work}/corpus)
endif()
file(MAKE_DIRECTORY ${corpus})
execute_process(
  COMMAND ${exe} -seed=1 -max_total_time=${SECONDS} -timeout=${TIMEOUT} -max_len=${max_len}
          -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${work}/ ${corpus} ${seeds}
  WORKING_DIRECTORY ${work}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" units "${out}")
string(REGEX MATCHALL "#[0-9]+[^\n]*cov: [0-9]+ ft: [0-9]+" progress "${out}")
list(POP_BACK progress last)
# Edges covered, of the instrumented edges of the whole binary (every linked library of
# the project), and libFuzzer's features (edges with hit counts, comparisons).
string(REGEX MATCH "cov: ([0-9]+) ft: ([0-9]+)" _ "${last}")
set(coverage "cov ${CMAKE_MATCH_1}")
set(features "${CMAKE_MATCH_2}")
string(REGEX MATCH "Loaded 1 modules +\\(([0-9]+) inline 8-bit counters" _ "${out}")
if(CMAKE_MATCH_1)
  string(APPEND coverage " of ${CMAKE_MATCH_1} edges")
endif()
string(APPEND coverage ", ft ${features}")
file(GLOB grown ${corpus}/*)
list(LENGTH grown corpus_size)
message(STATUS "${FUZZER}: ${seed_count} seeds, ${SECONDS} s: ${units}, ${coverage}, "
               "corpus ${corpus_size} inputs")
if(NOT rc EQUAL 0)
  file(GLOB artifacts ${work}/crash-* ${work}/timeout-* ${work}/leak-* ${work}/oom-*)
  message(FATAL_ERROR "${FUZZER} found a problem (exit ${rc}); input kept in ${artifacts}\n"
                      "reproduce: ${exe} <input>\n${out}")
endif()
