# Everything between the scenario and the firmware: physics, radio, ground station,
# monitors, reports, the lock-step loop and the crazysim command line.
file(GLOB_RECURSE RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER RUNTIME_SOURCES EXCLUDE REGEX ".*/runtime/cli/main\\.cpp$")
add_library(runtime STATIC ${RUNTIME_SOURCES})
target_include_directories(runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(runtime SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(runtime PUBLIC firmware dsl ${Simbody_LIBRARIES} Eigen3::Eigen
  NLopt::nlopt nlohmann_json::nlohmann_json fmt::fmt CLI11::CLI11 pthread)
target_compile_definitions(runtime PUBLIC CRAZYSIM_VERSION="${PROJECT_VERSION}")

add_executable(crazysim cli/main.cpp)
target_link_libraries(crazysim PRIVATE runtime)
set_target_properties(crazysim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
