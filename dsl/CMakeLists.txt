# The scenario model and the scenario language. Depends on nothing else of the project.
file(GLOB_RECURSE DSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dsl STATIC ${DSL_SOURCES})
target_include_directories(dsl PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(dsl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# g++ 12 warns falsely about std::optional<double> read after a has_value() check.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(dsl PRIVATE -Wno-maybe-uninitialized)
endif()
