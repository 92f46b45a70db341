# One Crazyflie's flight stack. Includes nothing from dsl/, runtime/ or Simbody.
file(GLOB_RECURSE FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(firmware STATIC ${FIRMWARE_SOURCES})
target_include_directories(firmware PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(firmware PROPERTIES POSITION_INDEPENDENT_CODE ON)
