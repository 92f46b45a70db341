# docs/firmware-toc.md is what `crazysim firmware markdown` prints: the table of every param
# and log with its type, flags, unit and description, generated from the firmware itself.
# Regenerate with: build/crazysim firmware markdown > docs/firmware-toc.md
execute_process(COMMAND ${CRAZYSIM} firmware markdown OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "crazysim firmware markdown: exit ${rc}")
endif()
file(READ ${SRC}/docs/firmware-toc.md doc)
if(NOT out STREQUAL doc)
  file(WRITE ${OUT_DIR}/firmware-toc.md "${out}")
  message(FATAL_ERROR "docs/firmware-toc.md differs from `crazysim firmware markdown` "
                      "(written to ${OUT_DIR}/firmware-toc.md): regenerate it")
endif()
