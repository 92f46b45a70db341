# CTest editors.tmgrammar: the TextMate grammar (editors/vscode/syntaxes/scn.tmLanguage.json)
# run by VS Code's own engine (vscode-textmate and Oniguruma, through vscode-tmgrammar-test
# from npm's registry) against the scope assertions of tests/editors/syntax/*.test. The
# package is installed once into the build tree (CACHE). Without npm, or without the
# registry, the test says SKIP: it never fails for lack of a network.
# Run with -DSRC=<source tree> -DCACHE=<folder for node_modules>.
cmake_minimum_required(VERSION 3.25)
find_program(NPM npm)
find_program(NODE NAMES node nodejs)
if(NOT NPM OR NOT NODE)
  message("SKIP: npm or node is not installed (.ci/setup installs them when it can)")
  return()
endif()
set(tool ${CACHE}/node_modules/.bin/vscode-tmgrammar-test)
if(NOT EXISTS ${tool})
  file(MAKE_DIRECTORY ${CACHE})
  execute_process(COMMAND ${NPM} install --no-audit --no-fund --prefix ${CACHE}
                          vscode-tmgrammar-test@0.1.3
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${tool})
    message("SKIP: npm could not install vscode-tmgrammar-test (no registry?):\n${err}")
    return()
  endif()
endif()
file(GLOB tests ${SRC}/tests/editors/syntax/*.test)
if(NOT tests)
  message(FATAL_ERROR "no grammar tests in ${SRC}/tests/editors/syntax")
endif()
execute_process(COMMAND ${NODE} ${tool} -g ${SRC}/editors/vscode/syntaxes/scn.tmLanguage.json
                        ${tests}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vscode-tmgrammar-test failed (exit ${rc})")
endif()
