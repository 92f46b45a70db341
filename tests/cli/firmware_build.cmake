# `crazysim firmware build`: a small made-up checkout with a file that does not compile
# gives the compiler's located error and exit 2; the stock release vendored beside the
# repository (../shared/vendor/crazyflie-firmware, or /work/shared/vendor/...) builds, the
# core flight stack among its compiled files, and a second build is a cache hit. Without
# the vendored release that part is skipped with a message.
set(dir ${OUT_DIR}/firmware_build)
file(REMOVE_RECURSE ${dir})
set(ENV{CRAZYSIM_CACHE_DIR} ${dir}/cache)

set(fake ${dir}/fake)
file(WRITE ${fake}/Kconfig "config GOOD\n    bool \"good\"\n    default y\nconfig BAD\n    bool \"bad\"\n")
file(WRITE ${fake}/configs/cf2_defconfig "CONFIG_BAD=y\n")
file(WRITE ${fake}/Makefile "INCLUDES += -I$(srctree)/src/config -I$(srctree)/src/modules/interface\n")
file(WRITE ${fake}/src/config/FreeRTOSConfig.h "#define configTICK_RATE_HZ 1000\n#define configMINIMAL_STACK_SIZE 150\n")
file(WRITE ${fake}/src/Kbuild "obj-y += modules/\nobj-y += drivers/\n")
file(WRITE ${fake}/src/drivers/Kbuild "obj-y += chip.o\n")
file(WRITE ${fake}/src/drivers/chip.c "this is not C\n")
file(WRITE ${fake}/src/modules/Kbuild "obj-y += src/\n")
file(WRITE ${fake}/src/modules/interface/good.h "#include \"FreeRTOS.h\"\nint good(void);\n")
file(WRITE ${fake}/src/modules/src/Kbuild "obj-$(CONFIG_GOOD) += good.o\nobj-$(CONFIG_BAD) += bad.o\nobj-$(CONFIG_NONE) += none.o\n")
file(WRITE ${fake}/src/modules/src/good.c "#include \"good.h\"\nint good(void) { return CONFIG_GOOD; }\n")
file(WRITE ${fake}/src/modules/src/bad.c "#include \"good.h\"\nint bad(void) { return undeclared_name; }\n")
file(WRITE ${fake}/src/modules/src/none.c "")
execute_process(COMMAND ${CRAZYSIM} firmware build ${fake} -v -j 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "src/modules/src/bad.c:2:[0-9]+: error: .+undeclared_name.+ undeclared")
  message(FATAL_ERROR "a file that does not compile: exit ${rc}, expected 2 and its located error\n${out}\n${err}")
endif()
if(NOT out MATCHES "compiled src/modules/src/good.c" OR
   NOT out MATCHES "skipped +src/modules/src/none.c: off in this configuration: CONFIG_NONE is not set" OR
   NOT out MATCHES "skipped +src/drivers/chip.c: driver")
  message(FATAL_ERROR "the -v listing:\n${out}")
endif()

include(${SRC}/tests/support/vendored_release.cmake)
require_vendored_release("no vendored crazyflie-firmware release (../shared/vendor/crazyflie-firmware); the real checkout's build is not tested")
execute_process(COMMAND ${CRAZYSIM} firmware build ${vendor} -v -j 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the vendored release does not build: exit ${rc}\n${out}\n${err}")
endif()
foreach(f modules/src/stabilizer.c modules/src/controller/controller_pid.c
          modules/src/controller/attitude_pid_controller.c
          modules/src/controller/position_controller_pid.c modules/src/controller/controller.c
          modules/src/estimator/estimator_kalman.c modules/src/estimator/estimator.c
          modules/src/kalman_core/kalman_core.c modules/src/commander.c
          modules/src/crtp_commander.c modules/src/crtp_commander_generic.c
          modules/src/crtp_commander_rpyt.c modules/src/crtp_commander_high_level.c
          modules/src/planner.c modules/src/pptraj.c modules/src/pptraj_compressed.c
          modules/src/supervisor.c modules/src/supervisor_state_machine.c
          modules/src/power_distribution_quadrotor.c modules/src/param_logic.c
          modules/src/log.c modules/src/crtp.c modules/src/system.c hal/src/sensors.c
          hal/src/syslink.c hal/src/radiolink.c hal/src/pm_stm32f4.c)
  if(NOT out MATCHES "compiled src/${f}\n")
    message(FATAL_ERROR "src/${f} is not among the compiled files:\n${out}")
  endif()
endforeach()
if(NOT out MATCHES "skipped +src/hal/src/usec_time.c: hardware: ")
  message(FATAL_ERROR "usec_time.c should be skipped as hardware:\n${out}")
endif()
execute_process(COMMAND ${CRAZYSIM} firmware build ${vendor}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\\(cached\\)")
  message(FATAL_ERROR "the second build is no cache hit: exit ${rc}\n${out}\n${err}")
endif()
message("${out}")
