# ctest -P script: install the core SDK from the build tree, check what it holds (the public headers
# only, no nlohmann-json in them, a version file that accepts this version and refuses the next minor,
# a pkg-config file), build the consumer against it with CMake and with pkg-config, and check that it
# generates the golden oak skeleton of tests/core/preset_test.cpp. Inputs: BUILD_DIR, SOURCE_DIR,
# WORK_DIR, VERSION (the project's), and the build's own CONSUMER_CXX_FLAGS / CONSUMER_LINKER_FLAGS (a
# sanitizer build links its runtime).
file(READ ${SOURCE_DIR}/tests/core/preset_test.cpp golden_source)
string(REGEX MATCH "\\{\"oak\", 0x([0-9a-f]+)ull\\}" _ "${golden_source}")
set(EXPECTED "${CMAKE_MATCH_1}")
if(EXPECTED STREQUAL "")
  message(FATAL_ERROR "no golden oak hash found in tests/core/preset_test.cpp")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/install_sdk.cmake)

# What is installed: the facade, no internal header, no third-party header but GLM's.
foreach(must seedwood/seedwood.h seedwood/version.h seedwood/forest/forest.h seedwood/parallel/job_system.h)
  if(NOT EXISTS ${prefix}/include/${must})
    message(FATAL_ERROR "${must} is not installed")
  endif()
endforeach()
foreach(internal seedwood/io/json_reader.h seedwood/forest/forest_impl.h seedwood/mesh/build_mesh.h
                 seedwood/animation/animate_tree.h)
  if(EXISTS ${prefix}/include/${internal})
    message(FATAL_ERROR "internal header ${internal} is installed")
  endif()
endforeach()
file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/*.h)
foreach(header IN LISTS installed)
  file(STRINGS ${prefix}/include/${header} includes REGEX "^#include ")
  foreach(line IN LISTS includes)
    if(NOT line MATCHES "^#include <(seedwood|glm)/" AND NOT line MATCHES "^#include <[a-z_]+>")
      message(FATAL_ERROR "${header}: '${line}' (a public header includes only <seedwood/…>, <glm/…> and the standard library)")
    endif()
  endforeach()
endforeach()
if(EXISTS ${prefix}/include/io OR EXISTS ${prefix}/include/forest)
  message(FATAL_ERROR "headers installed under generic paths in ${prefix}/include")
endif()

function(configure_consumer dir version result)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/sdk -B ${dir}
                          -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                          -DSEEDWOOD_EXPECTED_VERSION=${version} -DSEEDWOOD_INCLUDE_ROOT=${prefix}/include
                          "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  set(${result} ${rc} PARENT_SCOPE)
endfunction()

# The package version file: this version is found, the next minor (an API break before 1.0) is not.
string(REGEX REPLACE "^([0-9]+)\\.([0-9]+)\\..*" "\\1;\\2" mm "${VERSION}")
list(GET mm 0 major)
list(GET mm 1 minor)
math(EXPR next "${minor} + 1")
configure_consumer(${WORK_DIR}/next "${major}.${next}.0" rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "find_package(seedwood ${major}.${next}.0 EXACT) accepted the installed ${VERSION}")
endif()
configure_consumer(${WORK_DIR}/build ${VERSION} rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer against the installed package ${VERSION} failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed: ${rc}\n${out}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/sdk_consumer ${SOURCE_DIR}/presets/species/oak.json ${VERSION}
                OUTPUT_VARIABLE hash RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0 OR NOT hash STREQUAL EXPECTED)
  message(FATAL_ERROR "installed SDK generated oak hash '${hash}' (rc ${rc}), expected '${EXPECTED}'")
endif()

# pkg-config: the same consumer built by a plain compiler call from the .pc file alone.
find_program(PKG_CONFIG pkg-config)
find_program(CXX NAMES c++ g++ clang++)
if(PKG_CONFIG AND CXX)
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  execute_process(COMMAND ${PKG_CONFIG} --modversion seedwood OUTPUT_VARIABLE pcversion RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0 OR NOT pcversion STREQUAL VERSION)
    message(FATAL_ERROR "pkg-config --modversion seedwood gave '${pcversion}' (rc ${rc}), expected ${VERSION}")
  endif()
  execute_process(COMMAND ${PKG_CONFIG} --cflags --libs seedwood OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  separate_arguments(extra UNIX_COMMAND "${CONSUMER_CXX_FLAGS} ${CONSUMER_LINKER_FLAGS}")
  execute_process(COMMAND ${CXX} -std=c++20 ${extra} ${SOURCE_DIR}/tests/sdk/main.cpp ${flags} -o ${WORK_DIR}/pc_consumer
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building the consumer with pkg-config flags failed:\n${err}")
  endif()
  execute_process(COMMAND ${WORK_DIR}/pc_consumer ${SOURCE_DIR}/presets/species/oak.json ${VERSION}
                  OUTPUT_VARIABLE pchash RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0 OR NOT pchash STREQUAL EXPECTED)
    message(FATAL_ERROR "the pkg-config consumer generated '${pchash}' (rc ${rc}), expected '${EXPECTED}'")
  endif()
endif()
message(STATUS "installed SDK ${VERSION} (CMake package and pkg-config) generates the golden oak: ${hash}")
