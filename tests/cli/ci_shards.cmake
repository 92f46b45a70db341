# CI engines' shard conventions (runtime/cli/ci_shard.h): for GitLab, Bazel, Kubernetes and
# Slurm, K processes with the engine's variables set (as the engine sets them) each fly
# their shard, the summary says where the shard came from, and merging the K reports covers
# the suite exactly once (the same runs as one unsharded run); a missing one fails the merge.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
set(dir ${OUT_DIR}/ci_shards)
file(REMOVE_RECURSE ${dir})
set(head "duration 1 s\ndrone cf1 at (0, 0, 0) m\nat 0.2 s: cf1.takeoff(height: 0.5 m, duration: 0.5 s)\nexpect altitude(cf1) <= 1 m\n")
foreach(name one two three four five six seven)
  file(WRITE ${dir}/suite/${name}.scn "scenario \"${name}\"\n${head}")
endforeach()
file(WRITE ${dir}/suite/sweep.scn "scenario \"sweep\"\nsweep h in [0.3 m, 0.4 m, 0.5 m]\n${head}")

function(crazysim code)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${ENV} ${CRAZYSIM} ${ARGN}
                  WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "${ENV} crazysim ${ARGN}: exit ${rc}, expected ${code}\n${out}${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
  set(ERR "${err}" PARENT_SCOPE)
endfunction()

set(ENV "")
crazysim(0 check suite --json ${dir}/all.json)
file(READ ${dir}/all.json all)
string(JSON total LENGTH "${all}" scenarios)
crazysim(2 check suite --shard auto)
if(NOT ERR MATCHES "--shard auto: no CI engine's shard variables")
  message(FATAL_ERROR "--shard auto without variables: ${ERR}")
endif()

# merge_shards(NAME SHARD-OPTION VARS-FOR-SHARD-1 | VARS-FOR-SHARD-2 | VARS-FOR-SHARD-3)
function(merge_shards name engine option)
  set(reports "")
  set(k 0)
  set(vars "")
  foreach(word ${ARGN} "|")
    if(NOT word STREQUAL "|")
      list(APPEND vars ${word})
      continue()
    endif()
    math(EXPR k "${k} + 1")
    set(ENV ${vars})
    crazysim(0 check suite ${option} --json ${dir}/${name}${k}.json)
    if(NOT OUT MATCHES "crazysim check: shard ${k}/3 from ${engine} \\(" OR
       NOT OUT MATCHES "; shard ${k}/3 from ${engine} \\([^)]*\\); [^\n]* -> PASS\n")
      message(FATAL_ERROR "${name} shard ${k}: the summary does not say where it came from:\n${OUT}")
    endif()
    list(APPEND reports ${dir}/${name}${k}.json)
    set(vars "")
  endforeach()
  set(ENV "")
  crazysim(0 merge ${reports} --json ${dir}/${name}.json)
  file(READ ${dir}/${name}.json merged)
  string(JSON n LENGTH "${merged}" scenarios)
  if(NOT n EQUAL ${total})
    message(FATAL_ERROR "${name}: the merged shards hold ${n} runs, the suite ${total}")
  endif()
  list(REMOVE_AT reports 1)
  crazysim(2 merge ${reports})
  if(NOT ERR MATCHES "shard 2/3 of the suite is missing")
    message(FATAL_ERROR "${name}: a missing shard: ${ERR}")
  endif()
endfunction()

# GitLab `parallel: 3`: CI_NODE_INDEX 1..3, the plain default (no --shard).
merge_shards(gitlab GitLab ""
  CI_NODE_INDEX=1 CI_NODE_TOTAL=3 | CI_NODE_INDEX=2 CI_NODE_TOTAL=3 | CI_NODE_INDEX=3 CI_NODE_TOTAL=3)
# Bazel `shard_count = 3`: TEST_SHARD_INDEX 0..2, and the status file touched.
merge_shards(bazel Bazel "--shard=auto"
  TEST_SHARD_INDEX=0 TEST_TOTAL_SHARDS=3 TEST_SHARD_STATUS_FILE=${dir}/status1 |
  TEST_SHARD_INDEX=1 TEST_TOTAL_SHARDS=3 TEST_SHARD_STATUS_FILE=${dir}/status2 |
  TEST_SHARD_INDEX=2 TEST_TOTAL_SHARDS=3 TEST_SHARD_STATUS_FILE=${dir}/status3)
foreach(k 1 2 3)
  if(NOT EXISTS ${dir}/status${k})
    message(FATAL_ERROR "Bazel: TEST_SHARD_STATUS_FILE of shard ${k} was not touched")
  endif()
endforeach()
# Kubernetes Indexed Job, completions 3: JOB_COMPLETION_INDEX 0..2, the total from auto/3...
merge_shards(k8s Kubernetes "--shard=auto/3"
  JOB_COMPLETION_INDEX=0 | JOB_COMPLETION_INDEX=1 | JOB_COMPLETION_INDEX=2)
# ... or from CRAZYSIM_SHARD_TOTAL.
merge_shards(k8s_env Kubernetes ""
  JOB_COMPLETION_INDEX=0 CRAZYSIM_SHARD_TOTAL=3 | JOB_COMPLETION_INDEX=1 CRAZYSIM_SHARD_TOTAL=3 |
  JOB_COMPLETION_INDEX=2 CRAZYSIM_SHARD_TOTAL=3)
# Slurm `--array=1-3`: task ids from SLURM_ARRAY_TASK_MIN.
merge_shards(slurm Slurm "--shard=auto"
  SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 |
  SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 |
  SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3)

# An explicit --shard wins over the variables; wrong variables are an error, not the suite.
set(ENV CI_NODE_INDEX=2 CI_NODE_TOTAL=3)
crazysim(0 check suite --shard 1/1 --json ${dir}/explicit.json)
if(OUT MATCHES "from GitLab")
  message(FATAL_ERROR "--shard 1/1 took GitLab's variables:\n${OUT}")
endif()
set(ENV CI_NODE_INDEX=4 CI_NODE_TOTAL=3)
crazysim(2 check suite)
if(NOT ERR MATCHES "GitLab: CI_NODE_INDEX=4 CI_NODE_TOTAL=3 is not a shard of 3")
  message(FATAL_ERROR "wrong GitLab variables: ${ERR}")
endif()
# A Kubernetes pod without a total is no shard by default (said), an error with --shard auto.
set(ENV JOB_COMPLETION_INDEX=1)
crazysim(0 check suite --json ${dir}/pod.json)
if(NOT ERR MATCHES "not sharding: Kubernetes: JOB_COMPLETION_INDEX gives no total")
  message(FATAL_ERROR "a pod without a total: ${ERR}")
endif()
crazysim(2 check suite --shard auto)
message(STATUS "GitLab, Bazel, Kubernetes and Slurm shards merge to the whole suite")
