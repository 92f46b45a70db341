# docs/verification.md's CI recipes (GitHub Actions matrix, GitLab parallel:, Kubernetes
# Indexed Job, Slurm array): each YAML block parses, each shards and ends in merge
# (tests/cli/scripts/ci_recipes.py). The conventions themselves run in cli.ci_shards.
# Run by CTest with -DCRAZYSIM=<binary> -DSRC=<source dir> -DOUT_DIR=<scratch dir>.
find_program(PYTHON3 python3 REQUIRED)
execute_process(COMMAND ${PYTHON3} ${SRC}/tests/cli/scripts/ci_recipes.py ${SRC}/docs/verification.md
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "docs/verification.md's CI recipes (exit ${rc}):\n${out}${err}")
endif()
message(STATUS "the CI recipes parse, shard and merge")
