# A game runtime's view of Seedwood: find the installed package, link seedwood::core alone.
cmake_minimum_required(VERSION 3.25)
project(seedwood_sdk_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(seedwood REQUIRED)
add_executable(sdk_consumer main.cpp)
target_link_libraries(sdk_consumer PRIVATE seedwood::core)
