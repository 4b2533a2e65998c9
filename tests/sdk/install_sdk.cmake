# Included by the ctest -P scripts of this folder: a fresh install of the core SDK from BUILD_DIR into
# WORK_DIR/prefix (removing WORK_DIR first), as a game would get it. Sets `prefix`.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Unspecified
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
