# seedwood_core: the runtime library. No GL, no ImGui, no GLFW: a game links this alone.
# The source list is the table of contents of the runtime.
add_library(seedwood_core STATIC
  math/noise.cpp
  species/validate_species.cpp
  skeleton/generate_skeleton.cpp
  skeleton/centerline.cpp
  skeleton/forward_kinematics.cpp
  mesh/build_mesh.cpp
  forest/camera.cpp
)
add_library(seedwood::core ALIAS seedwood_core)

target_include_directories(seedwood_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/seedwood>)
target_link_libraries(seedwood_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE seedwood_warnings)
# Determinism: results must not depend on whether the compiler fuses a*b+c into an FMA.
target_compile_options(seedwood_core PRIVATE -ffp-contract=off)
set_target_properties(seedwood_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
