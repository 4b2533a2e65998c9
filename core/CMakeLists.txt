# seedwood_core: the runtime library. No GL, no ImGui, no GLFW: a game links this alone.
# The source list is the table of contents of the runtime.
add_library(seedwood_core STATIC
  math/noise.cpp
  species/validate_species.cpp
  species/param_docs.cpp
  skeleton/generate_skeleton.cpp
  skeleton/centerline.cpp
  skeleton/forward_kinematics.cpp
  lod/lod_view.cpp
  lod/tree_bounds.cpp
  lod/select_lod.cpp
  lod/lod_budget.cpp
  lod/lod_triangle_count.cpp
  mesh/build_mesh.cpp
  forest/camera.cpp
  wind/trajectory.cpp
  wind/wind_field.cpp
  animation/joint_axes.cpp
  animation/procedural_response.cpp
  animation/animation_lod.cpp
  animation/physical_store.cpp
  animation/physics_step.cpp
  animation/animate_tree.cpp
  forest/forest.cpp
  forest/picking.cpp
  io/atomic_file.cpp
  io/species_io.cpp
  io/species_binary.cpp
  io/forest_io.cpp
  io/load_scene.cpp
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
