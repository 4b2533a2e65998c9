# ctest -P script: builds examples/forest_walk against the INSTALLED package (the game's way), packs a
# forest with `seedwood pack`, runs the example's headless build on the pack (loaded from memory), and
# checks that it grows the same trees as `seedwood info` of the pack (skeleton hashes) and covers the
# same pixels as `seedwood render` of the pack from the same camera (intersection over union of the
# forest's pixels, against a render of the same forest without trees). Inputs:
# BUILD_DIR, SOURCE_DIR, WORK_DIR, SEEDWOOD (the executable), COVERAGE (tests/sdk/image_coverage), FOREST.
include(${CMAKE_CURRENT_LIST_DIR}/install_sdk.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/forest_walk -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example against the installed package failed:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the example failed:\n${out}")
endif()

# The pack the game ships, and its JSON files (for the tree-less background render below).
set(pack ${WORK_DIR}/forest.swpack)
execute_process(COMMAND ${SEEDWOOD} pack ${FOREST} -o ${pack} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "seedwood pack ${FOREST} failed:\n${out}")
endif()
execute_process(COMMAND ${SEEDWOOD} unpack ${pack} -o ${WORK_DIR}/unpacked RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "seedwood unpack failed:\n${out}")
endif()

set(size 480 270)
execute_process(COMMAND ${WORK_DIR}/build/forest_walk_headless ${pack} --frames 1 --budget 0 --size ${size} --no-ground
                        --png ${WORK_DIR}/example.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE example ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "forest_walk_headless failed (${rc}):\n${example}${err}")
endif()
execute_process(COMMAND ${SEEDWOOD} info ${pack} RESULT_VARIABLE rc OUTPUT_VARIABLE info)
string(REGEX MATCHALL "tree +[0-9]+ [^\n]*hash ([0-9a-f]+)" info_lines "${info}")
set(info_hashes "")
foreach(line IN LISTS info_lines)
  string(REGEX REPLACE ".*hash ([0-9a-f]+)$" "\\1" h "${line}")
  list(APPEND info_hashes ${h})
endforeach()
string(REGEX MATCHALL "tree [0-9]+ [0-9a-f]+\n" example_lines "${example}")
set(example_hashes "")
foreach(line IN LISTS example_lines)
  string(REGEX REPLACE "tree [0-9]+ ([0-9a-f]+)\n" "\\1" h "${line}")
  list(APPEND example_hashes ${h})
endforeach()
list(LENGTH info_hashes count)
if(count EQUAL 0 OR NOT info_hashes STREQUAL example_hashes)
  message(FATAL_ERROR "skeleton hashes differ:\n seedwood info: ${info_hashes}\n example:       ${example_hashes}")
endif()

# The reference, and the same render without trees (its sky and ground), to find the forest's pixels.
# The unpacked forest file's species paths are relative to its folder, so the copy sits beside it.
file(READ ${WORK_DIR}/unpacked/forest.json empty_text)
string(JSON empty_text SET "${empty_text}" trees "[]")
file(WRITE ${WORK_DIR}/unpacked/empty.json "${empty_text}")
foreach(pair "reference;${pack}" "background;${WORK_DIR}/unpacked/empty.json")
  list(GET pair 0 name)
  list(GET pair 1 file)
  execute_process(COMMAND ${SEEDWOOD} render ${file} -o ${WORK_DIR}/${name}.png --width 480 --height 270 --no-shadows
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "seedwood render ${file} failed:\n${out}")
  endif()
endforeach()
# The example clears to (0.56, 0.64, 0.76), the renderer's horizon colour, as bytes. Its leaves are its own
# shader's blades, not the renderer's leaf textures, so the masks differ along every leaf edge: measured IoU
# 0.76 on the grove; the tree-less image in place of the example's scores 0.15.
execute_process(COMMAND ${COVERAGE} ${WORK_DIR}/reference.png ${WORK_DIR}/background.png ${WORK_DIR}/example.png
                        143 163 194 0.7
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the example and seedwood render cover different pixels: ${out}")
endif()
message(STATUS "forest_walk grows ${count} trees with seedwood's hashes and covers the same pixels")
