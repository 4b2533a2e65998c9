# ctest -P script: install the core SDK from the build tree, build the consumer against it, and check
# that it generates the golden oak skeleton of tests/core/preset_test.cpp. Inputs: BUILD_DIR, SOURCE_DIR, WORK_DIR,
# and the build's own CONSUMER_CXX_FLAGS / CONSUMER_LINKER_FLAGS (a sanitizer build links its runtime).
file(READ ${SOURCE_DIR}/tests/core/preset_test.cpp golden_source)
string(REGEX MATCH "\\{\"oak\", 0x([0-9a-f]+)ull\\}" _ "${golden_source}")
set(EXPECTED "${CMAKE_MATCH_1}")
if(EXPECTED STREQUAL "")
  message(FATAL_ERROR "no golden oak hash found in tests/core/preset_test.cpp")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix --component Unspecified
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/sdk -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer against the installed package failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/sdk_consumer ${SOURCE_DIR}/presets/species/oak.json
                OUTPUT_VARIABLE hash RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0 OR NOT hash STREQUAL EXPECTED)
  message(FATAL_ERROR "installed SDK generated oak hash '${hash}' (rc ${rc}), expected '${EXPECTED}'")
endif()
message(STATUS "installed SDK generates the golden oak: ${hash}")
