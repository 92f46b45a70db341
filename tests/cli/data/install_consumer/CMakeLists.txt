# A project of a crazysim user: finds the installed package and links the client library.
cmake_minimum_required(VERSION 3.25)
project(install_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(crazysim 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE crazysim::client)
# What the package tells a user besides the library.
file(WRITE ${PROJECT_BINARY_DIR}/package_paths.txt
  "sdk=${crazysim_SDK_DIR}\nexecutable=${crazysim_EXECUTABLE}\n")
