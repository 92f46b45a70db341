# The vendored crazyflie-firmware release the firmware tests fly (../shared/vendor beside
# the source tree, or /work/shared/vendor on the team's machines): require_vendored_release
# sets `vendor` to its folder, or prints "SKIP: <why>" and returns from the calling test
# script (CTest marks it skipped: tests/CMakeLists.txt's SKIP_REGULAR_EXPRESSION). Kept out
# of tests/cli, whose every .cmake is a test.
macro(require_vendored_release why)
  set(vendor "")
  foreach(candidate ${SRC}/../shared/vendor/crazyflie-firmware /work/shared/vendor/crazyflie-firmware)
    if(EXISTS ${candidate}/Kconfig AND vendor STREQUAL "")
      set(vendor ${candidate})
    endif()
  endforeach()
  if(vendor STREQUAL "")
    message("SKIP: ${why}")
    return()
  endif()
endmacro()
