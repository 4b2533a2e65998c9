# forest_walk, built against the INSTALLED Seedwood package, as a game would build:
#   cmake -S examples/forest_walk -B build/forest_walk -DCMAKE_PREFIX_PATH=<seedwood prefix>
# forest_walk opens a GLFW window; forest_walk_headless draws on OSMesa (CI, no display).
cmake_minimum_required(VERSION 3.25)
project(forest_walk CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(seedwood 0.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
# stb_image_write (Debian libstb-dev) writes the PNG of the last frame.
find_library(STB_LIBRARY stb REQUIRED)

add_executable(forest_walk main.cpp)
target_link_libraries(forest_walk PRIVATE seedwood::core glfw OpenGL::GL ${STB_LIBRARY})
add_executable(forest_walk_headless main.cpp)
target_compile_definitions(forest_walk_headless PRIVATE FOREST_WALK_HEADLESS)
target_link_libraries(forest_walk_headless PRIVATE seedwood::core PkgConfig::OSMESA ${STB_LIBRARY})
