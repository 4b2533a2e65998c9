cmake_minimum_required(VERSION 3.25)
project(seedwood VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEEDWOOD_BUILD_EDITOR "Build the widgets and the seedwood executable (needs ImGui, GLFW, OSMesa)" ON)
option(SEEDWOOD_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)

# Every target of ours gets the same warnings.
add_library(seedwood_warnings INTERFACE)
if(MSVC)
  target_compile_options(seedwood_warnings INTERFACE /W4)
else()
  target_compile_options(seedwood_warnings INTERFACE -Wall -Wextra -Wpedantic)
endif()
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string concatenation at -O2
# (GCC bug 105329); they point at <bits/char_traits.h>, not at our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(seedwood_warnings INTERFACE -Wno-restrict)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(core)
add_subdirectory(bench)
if(SEEDWOOD_BUILD_EDITOR)
  add_subdirectory(widgets)
  add_subdirectory(editor)
endif()
if(SEEDWOOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
