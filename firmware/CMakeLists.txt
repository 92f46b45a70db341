# One Crazyflie's flight stack. Includes nothing from dsl/, runtime/ or Simbody.
file(GLOB_RECURSE FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(firmware STATIC ${FIRMWARE_SOURCES})
target_include_directories(firmware PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/crazysim>)
set_target_properties(firmware PROPERTIES POSITION_INDEPENDENT_CODE ON
  OUTPUT_NAME crazysim_firmware)

# The C SDK that apps compile against (firmware/sdk/include: the real header names). Only
# its implementation (firmware/sdk/sdk_*.cpp) sees those headers, so that their names
# (controller.h, log.h, ...) never shadow another include.
set(CRAZYSIM_SDK_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include CACHE INTERNAL "")
file(GLOB SDK_IMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/sdk_*.cpp)
set_property(SOURCE ${SDK_IMPL_SOURCES} APPEND PROPERTY INCLUDE_DIRECTORIES
  ${CRAZYSIM_SDK_INCLUDE_DIR})

# The executables that load apps export the SDK's functions to them (and only those): the
# linker's dynamic list, made from firmware/sdk/sdk_symbols.h.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/sdk_symbols.h SDK_SYMBOL_LINES REGEX "^SDK_SYMBOL\\(")
set(SDK_DYNLIST "{\n")
foreach(line ${SDK_SYMBOL_LINES})
  string(REGEX REPLACE "^SDK_SYMBOL\\(([A-Za-z0-9_]+)\\).*" "\\1" sym "${line}")
  string(APPEND SDK_DYNLIST "  ${sym};\n")
endforeach()
string(APPEND SDK_DYNLIST "};\n")
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/crazysim_sdk.dynlist CONTENT "${SDK_DYNLIST}")
set(CRAZYSIM_SDK_DYNLIST ${PROJECT_BINARY_DIR}/crazysim_sdk.dynlist CACHE INTERNAL "")
function(crazysim_export_sdk target)
  target_link_options(${target} PRIVATE "LINKER:--dynamic-list=${CRAZYSIM_SDK_DYNLIST}")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${CRAZYSIM_SDK_DYNLIST})
endfunction()

# Installed: the SDK where an installed crazysim looks for it (<prefix>/share/crazysim/sdk,
# runtime/apps/app_build.cpp), and the firmware's headers and library for the C++ client
# library (the client speaks CRTP through firmware/crtp.h).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include ${CMAKE_CURRENT_SOURCE_DIR}/sdk/src
  ${CMAKE_CURRENT_SOURCE_DIR}/sdk/platform
  DESTINATION ${CMAKE_INSTALL_DATADIR}/crazysim/sdk COMPONENT sdk)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crazysim/firmware COMPONENT dev
  FILES_MATCHING PATTERN "*.h" PATTERN "*.inc" PATTERN "sdk" EXCLUDE)
install(TARGETS firmware EXPORT crazysimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  COMPONENT dev)
