# Writes what `crazysim manpage` and `crazysim completion bash|zsh` print into OUT (a
# folder): crazysim.1.gz, crazysim.bash, _crazysim. Run after the program links
# (runtime/CMakeLists.txt), with -DCRAZYSIM=<program> -DOUT=<folder>.
file(MAKE_DIRECTORY ${OUT})
foreach(job "manpage;crazysim.1" "completion;bash;crazysim.bash" "completion;zsh;_crazysim")
  list(POP_BACK job name)
  execute_process(COMMAND ${CRAZYSIM} ${job} OUTPUT_FILE ${OUT}/${name}.new RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "crazysim ${job}: exit ${rc}")
  endif()
  file(COPY_FILE ${OUT}/${name}.new ${OUT}/${name} ONLY_IF_DIFFERENT)
  file(REMOVE ${OUT}/${name}.new)
endforeach()
# gzip without a time stamp, so that the page's bytes depend on its text only.
file(TIMESTAMP ${OUT}/crazysim.1 page_time "%s")
if(NOT EXISTS ${OUT}/crazysim.1.gz OR ${OUT}/crazysim.1 IS_NEWER_THAN ${OUT}/crazysim.1.gz)
  file(ARCHIVE_CREATE OUTPUT ${OUT}/crazysim.1.gz PATHS ${OUT}/crazysim.1 FORMAT raw
       COMPRESSION GZip MTIME 0)
endif()
