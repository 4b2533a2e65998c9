# seedwood_core: the runtime library. No GL, no ImGui, no GLFW: a game links this alone.
# The source list is the table of contents of the runtime.
add_library(seedwood_core STATIC
  math/noise.cpp
  species/validate_species.cpp
  skeleton/generate_skeleton.cpp
  skeleton/centerline.cpp
  skeleton/forward_kinematics.cpp
  view/camera.cpp
  view/frame_tree.cpp
  lod/lod_view.cpp
  lod/tree_bounds.cpp
  lod/select_lod.cpp
  lod/lod_budget.cpp
  lod/lod_triangle_count.cpp
  mesh/build_mesh.cpp
  mesh/rest_mesh.cpp
  mesh/branch_palette.cpp
  mesh/pose_rest_mesh.cpp
  forest/gpu_forest.cpp
  wind/trajectory.cpp
  wind/wind_field.cpp
  animation/joint_axes.cpp
  animation/procedural_response.cpp
  animation/animation_lod.cpp
  animation/physical_store.cpp
  animation/physics_step.cpp
  animation/step_plan.cpp
  animation/animate_tree.cpp
  parallel/thread_pool.cpp
  forest/forest.cpp
  forest/picking.cpp
  io/read_text_file.cpp
  io/json_reader.cpp
  io/species_io.cpp
  io/byte_writer.cpp
  io/byte_reader.cpp
  io/species_binary.cpp
  io/seed_pack.cpp
  io/forest_io.cpp
  io/load_scene.cpp
  io/format_docs.cpp
)
add_library(seedwood::core ALIAS seedwood_core)

target_include_directories(seedwood_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/seedwood>)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 and deflate of seed packs (core/io/seed_pack.h)
target_link_libraries(seedwood_core
  PUBLIC glm::glm nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ZLIB::ZLIB $<BUILD_INTERFACE:seedwood_warnings>)
# Determinism: results must not depend on whether the compiler fuses a*b+c into an FMA.
target_compile_options(seedwood_core PRIVATE -ffp-contract=off)
set_target_properties(seedwood_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)

# Installable SDK: `cmake --install` puts libseedwood_core.a, its headers under include/seedwood/
# and a CMake package (find_package(seedwood) → seedwood::core) for game runtimes.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS seedwood_core EXPORT seedwoodTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/seedwood
        FILES_MATCHING PATTERN "*.h")
install(EXPORT seedwoodTargets NAMESPACE seedwood:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seedwood)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfig.cmake
     "include(CMakeFindDependencyMacro)\nfind_dependency(glm)\nfind_dependency(nlohmann_json)\nfind_dependency(Threads)\nfind_dependency(ZLIB)\n"
     "include(\${CMAKE_CURRENT_LIST_DIR}/seedwoodTargets.cmake)\n")
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seedwood)
