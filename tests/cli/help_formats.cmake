# `crazysim completion bash|zsh` and `crazysim manpage` (runtime/cli/help_formats.cpp):
# - bash: the script, sourced, completes subcommands, nested ones, each one's options and,
#   where a file goes, file names, as a user pressing Tab would see them;
# - zsh: the script parses (`zsh -n`, when zsh is installed);
# - the manual page names every subcommand of `crazysim --help` and every option of
#   `check --help`, renders with groff without a warning (when groff is installed), and is
#   what the build put in build/help/crazysim.1 (the file the package installs, gzipped);
# - another shell is an error, exit 2.
set(dir ${OUT_DIR}/help_formats)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})

function(run out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${SRC})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

run(bash_script ${CRAZYSIM} completion bash)
file(WRITE ${dir}/crazysim.bash "${bash_script}")
# What Tab offers after the words typed: `typed` is the command line, the last word the one
# being completed ("" for a new word).
function(expect_completion typed expected)
  string(REGEX MATCHALL "[^ ]+" words "${typed}")
  list(LENGTH words n)
  set(array "")
  foreach(w IN LISTS words)
    string(APPEND array " '${w}'")
  endforeach()
  if(typed MATCHES " $")  # a new word
    string(APPEND array " ''")
    set(cword ${n})
  else()
    math(EXPR cword "${n} - 1")
  endif()
  # A script file: a semicolon in an argument would split it into a CMake list.
  file(WRITE ${dir}/tab.sh "source ${dir}/crazysim.bash
COMP_WORDS=(${array})
COMP_CWORD=${cword}
_crazysim
printf '%s\\n' \"\${COMPREPLY[@]}\"
")
  run(got bash ${dir}/tab.sh)
  string(STRIP "${got}" got)
  string(REPLACE "\n" " " got "${got}")
  if(NOT got STREQUAL "${expected}")
    message(FATAL_ERROR "Tab after `${typed}` offers `${got}`, expected `${expected}`")
  endif()
endfunction()
expect_completion("crazysim fi" "firmware")
expect_completion("crazysim firmware d" "diff")
expect_completion("crazysim firmware diff x.scn --ag" "--against")
expect_completion("crazysim check --ju" "--junit")
expect_completion("crazysim -j 2 check --allow" "--allow-empty")
expect_completion("crazysim app " "build sdk")
expect_completion("crazysim check scenarios/sho" "scenarios/show.scn")
expect_completion("crazysim completion " "bash zsh")

find_program(zsh zsh)
if(zsh)
  run(zsh_script ${CRAZYSIM} completion zsh)
  file(WRITE ${dir}/_crazysim "${zsh_script}")
  run(ignored ${zsh} -n ${dir}/_crazysim)
else()
  message(STATUS "no zsh: its script's syntax is not checked")
endif()

run(page ${CRAZYSIM} manpage)
if(NOT page MATCHES "^\\.TH CRAZYSIM 1 ")
  message(FATAL_ERROR "the manual page does not start with .TH:\n${page}")
endif()
run(help ${CRAZYSIM} --help)
string(REGEX REPLACE ".*Subcommands:\n" "" subs "${help}")
string(REGEX MATCHALL "\n  [a-z]+" names "\n${subs}")
list(LENGTH names n_names)
if(n_names LESS 8)
  message(FATAL_ERROR "--help lists ${n_names} subcommands:\n${help}")
endif()
foreach(name IN LISTS names)
  string(STRIP "${name}" name)
  if(NOT page MATCHES "\n\\.SS \"crazysim ${name}")
    message(FATAL_ERROR "the manual page has no section for `crazysim ${name}`")
  endif()
endforeach()
run(check_help ${CRAZYSIM} check --help)
string(REGEX MATCHALL "--[a-z-]+" check_options "${check_help}")
list(REMOVE_DUPLICATES check_options)
foreach(o IN LISTS check_options)
  string(REPLACE "-" "\\-" roff_o "${o}")
  string(FIND "${page}" "${roff_o}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the manual page lacks check's ${o}")
  endif()
endforeach()
file(WRITE ${dir}/crazysim.1 "${page}")
file(READ ${OUT_DIR}/../help/crazysim.1 built)
if(NOT built STREQUAL page)
  message(FATAL_ERROR "build/help/crazysim.1 is not what `crazysim manpage` prints")
endif()
find_program(groff groff)
if(groff)
  execute_process(COMMAND ${groff} -man -Tutf8 -P-cbou -ww ${dir}/crazysim.1 OUTPUT_VARIABLE text
                  ERROR_VARIABLE warnings RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT warnings STREQUAL "" OR NOT text MATCHES "EXIT STATUS")
    message(FATAL_ERROR "groff: exit ${rc}, warnings:\n${warnings}")
  endif()
else()
  message(STATUS "no groff: the manual page is not rendered")
endif()

execute_process(COMMAND ${CRAZYSIM} completion fish RESULT_VARIABLE rc OUTPUT_QUIET
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "fish")
  message(FATAL_ERROR "`completion fish`: exit ${rc}\n${err}")
endif()
