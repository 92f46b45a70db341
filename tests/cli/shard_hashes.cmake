# Every report's manifest holds each input's content hash (FNV-1a 64 of its bytes): merge
# refuses shards whose files differ (a checkout changed between the shards), naming them;
# and shards balanced by a timing file record its hash, so merge refuses shards split by
# different timing files (a file could fall between them) or mixed with hashed ones.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
set(work ${OUT_DIR}/shard_hashes)
file(REMOVE_RECURSE ${work})
set(head "duration 1 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 0.5 s)\n")
foreach(checkout a b)
  foreach(name one two three four five six)
    file(WRITE ${work}/${checkout}/suite/${name}.scn "scenario \"${name}\"\n${head}expect altitude(cf1) <= 1 m\n")
  endforeach()
endforeach()
# Checkout b has another three.scn: same name, other bytes.
file(WRITE ${work}/b/suite/three.scn "scenario \"three\"\n${head}expect altitude(cf1) <= 2 m\n")

function(crazysim code)
  execute_process(COMMAND ${CRAZYSIM} ${ARGN} WORKING_DIRECTORY ${work} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}${err}")
  endif()
  set(ERR "${err}" PARENT_SCOPE)
endfunction()

crazysim(0 check a/suite --shard 1/2 --json ${work}/a1.json)
crazysim(0 check a/suite --shard 2/2 --json ${work}/a2.json)
crazysim(0 check b/suite --shard 2/2 --json ${work}/b2.json)
file(READ ${work}/a1.json json)
string(JSON hash GET "${json}" suite hashes one.scn)
if(NOT hash MATCHES "^fnv1a64:[0-9a-f]+$")
  message(FATAL_ERROR "no content hash for one.scn: ${hash}\n${json}")
endif()
crazysim(0 merge ${work}/a1.json ${work}/a2.json --json ${work}/aa.json)
crazysim(2 merge ${work}/a1.json ${work}/b2.json)
if(NOT ERR MATCHES "flew different contents of 1 file \\(three.scn\\): the files changed between the shards")
  message(FATAL_ERROR "merge of changed files: ${ERR}")
endif()

# Balanced by a timing file: the split is recorded; shards of different splits do not merge.
crazysim(0 check a/suite --durations ${work}/t1.json)
file(READ ${work}/t1.json t1)
string(JSON t1 SET "${t1}" durations_s "\"one.scn\"" "9")
file(WRITE ${work}/t2.json "${t1}")
crazysim(0 check a/suite --shard 1/2 --durations ${work}/t1.json --json ${work}/d1.json)
crazysim(0 check a/suite --shard 2/2 --durations ${work}/t1.json --json ${work}/d2.json)
crazysim(0 check a/suite --shard 2/2 --durations ${work}/t2.json --json ${work}/e2.json)
file(READ ${work}/d1.json json)
string(JSON split GET "${json}" suite split)
if(NOT split MATCHES "^durations fnv1a64:[0-9a-f]+$")
  message(FATAL_ERROR "the balanced shard does not record its split: ${split}")
endif()
crazysim(0 merge ${work}/d1.json ${work}/d2.json --json ${work}/dd.json)
crazysim(2 merge ${work}/d1.json ${work}/e2.json)
if(NOT ERR MATCHES "split the suite differently")
  message(FATAL_ERROR "merge of different splits: ${ERR}")
endif()
crazysim(2 merge ${work}/d1.json ${work}/a2.json)  # refused for the split, or an overlap first
if(NOT ERR MATCHES "split the suite differently \\(by hash and durations fnv1a64:|is in both")
  message(FATAL_ERROR "merge of a balanced and a hashed shard: ${ERR}")
endif()
# The balanced shards hold every run once: the merge has the six runs.
file(READ ${work}/dd.json json)
string(JSON n LENGTH "${json}" scenarios)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "the balanced shards merged hold ${n} runs, not 6")
endif()
crazysim(2 check a/suite --shard 1/2 --durations ${work}/missing.json)
message(STATUS "content hashes and timing files: merge refuses what changed between shards")
