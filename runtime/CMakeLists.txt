# Everything between the scenario and the firmware, one static library per module
# (runtime_world, runtime_sensors, ...). USES names the project modules a module may
# include, exactly as the layering table in docs/architecture.md says (the CTest
# cli.layering checks every #include against that table and this file against it too);
# LIBS its outside libraries.
function(runtime_module name)
  cmake_parse_arguments(M "" "" "USES;LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/runtime/cli/main\\.cpp$")
  set(uses "")
  foreach(u ${M_USES})
    if(u STREQUAL "firmware" OR u STREQUAL "dsl")
      list(APPEND uses ${u})
    else()
      list(APPEND uses runtime_${u})
    endif()
  endforeach()
  if(sources)
    add_library(runtime_${name} STATIC ${sources})
    target_include_directories(runtime_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/crazysim>)
    target_link_libraries(runtime_${name} PUBLIC ${uses} ${M_LIBS})
  else()  # header-only
    add_library(runtime_${name} INTERFACE)
    target_include_directories(runtime_${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/crazysim>)
    target_link_libraries(runtime_${name} INTERFACE ${uses} ${M_LIBS})
  endif()
endfunction()

runtime_module(random)
runtime_module(world USES random firmware dsl LIBS ${Simbody_LIBRARIES} Eigen3::Eigen)
target_include_directories(runtime_world SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
runtime_module(sensors USES world random firmware dsl)
runtime_module(radio USES random firmware dsl)
runtime_module(client USES firmware LIBS nlohmann_json::nlohmann_json pthread)
runtime_module(ground USES world radio client random firmware dsl LIBS NLopt::nlopt)
runtime_module(monitor USES random dsl LIBS Eigen3::Eigen fmt::fmt)
runtime_module(apps USES firmware dsl LIBS ${CMAKE_DL_LIBS} pthread)
# Apps compile against the SDK; the source tree's copy is the last resort after an
# installed one (runtime/apps/app_build.h, find_sdk_dir).
target_compile_definitions(runtime_apps PRIVATE
  CRAZYSIM_SOURCE_SDK_DIR="${PROJECT_SOURCE_DIR}/firmware/sdk")
runtime_module(fwbuild USES apps)
runtime_module(fwloop USES fwbuild apps firmware LIBS ${CMAKE_DL_LIBS})
runtime_module(sim USES world sensors radio ground monitor apps fwloop fwbuild random firmware dsl LIBS pthread)
runtime_module(report USES sim monitor dsl LIBS nlohmann_json::nlohmann_json fmt::fmt pugixml::pugixml)
runtime_module(serve USES sim radio report firmware dsl LIBS pthread)
runtime_module(lsp USES firmware dsl LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(runtime_lsp PRIVATE CRAZYSIM_VERSION="${PROJECT_VERSION}")
runtime_module(cli USES serve report sim monitor ground client radio world fwbuild apps lsp firmware dsl
  LIBS CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(runtime_report PUBLIC CRAZYSIM_VERSION="${PROJECT_VERSION}")

# The whole runtime but the command line, for examples and tests.
add_library(runtime INTERFACE)
target_link_libraries(runtime INTERFACE runtime_random runtime_world runtime_sensors
  runtime_radio runtime_client runtime_ground runtime_monitor runtime_apps runtime_fwbuild runtime_fwloop runtime_sim
  runtime_report runtime_serve)

add_executable(crazysim cli/main.cpp)
target_link_libraries(crazysim PRIVATE runtime_cli)
crazysim_export_sdk(crazysim)
set_target_properties(crazysim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Installed: the program, and the C++ client library (cflib's connection sequence, params,
# logs, high-level commander over UDP) as crazysim::client for find_package(crazysim).
install(TARGETS crazysim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# Its manual page and shell completions, generated from the program's own command line
# (runtime/cli/help_formats.cpp) each time it links.
set(CRAZYSIM_HELP_DIR ${PROJECT_BINARY_DIR}/help)
add_custom_command(TARGET crazysim POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DCRAZYSIM=$<TARGET_FILE:crazysim> -DOUT=${CRAZYSIM_HELP_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_formats.cmake
  COMMENT "crazysim's manual page and shell completions" VERBATIM)
install(FILES ${CRAZYSIM_HELP_DIR}/crazysim.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
  COMPONENT runtime)
install(FILES ${CRAZYSIM_HELP_DIR}/crazysim.bash
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME crazysim
  COMPONENT runtime)
install(FILES ${CRAZYSIM_HELP_DIR}/_crazysim
  DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions COMPONENT runtime)
# Installed as libcrazysim_client.a beside libcrazysim_firmware.a (not a generic name in
# /usr/lib).
set_target_properties(runtime_client PROPERTIES EXPORT_NAME client OUTPUT_NAME crazysim_client)
install(TARGETS runtime_client EXPORT crazysimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/client/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/crazysim/runtime/client COMPONENT dev
  FILES_MATCHING PATTERN "*.h")
