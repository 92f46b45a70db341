# Every C++ source of the project is formatted as .clang-format says (style practice 9).
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format not found (.ci/setup installs it)")
endif()
file(GLOB_RECURSE sources ${SRC}/dsl/*.cpp ${SRC}/dsl/*.h ${SRC}/firmware/*.cpp ${SRC}/firmware/*.h
     ${SRC}/runtime/*.cpp ${SRC}/runtime/*.h ${SRC}/tests/*.cpp ${SRC}/tests/*.h
     ${SRC}/examples/*.cpp ${SRC}/examples/*.h ${SRC}/examples/*.c ${SRC}/firmware/*.c
     ${SRC}/tests/*.c)
set(bad "")
foreach(f ${sources})
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${f} RESULT_VARIABLE rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    string(APPEND bad "  ${f}\n")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "not clang-formatted (run clang-format -i on them):\n${bad}")
endif()
