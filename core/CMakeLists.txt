# seedwood_core: the runtime library. No GL, no ImGui, no GLFW: a game links this alone.
# The source list is the table of contents of the runtime.
add_library(seedwood_core STATIC
  version.cpp
  math/noise.cpp
  species/validate_species.cpp
  skeleton/generate_skeleton.cpp
  skeleton/centerline.cpp
  skeleton/forward_kinematics.cpp
  skeleton/reach_bound.cpp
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
  mesh/packed_rest_mesh.cpp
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
  animation/species_response.cpp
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

# The public face: what `cmake --install` puts under include/seedwood/, included as <seedwood/…>. Public
# headers include only each other, as <seedwood/…>, and no third-party header but GLM's. Every other
# header of core/ is internal (caches, hot/cold layouts, the JSON reader) and may change in any release.
set(SEEDWOOD_PUBLIC_HEADERS
  seedwood.h
  version.h
  math/color.h
  math/transform.h
  species/species_params.h
  skeleton/skeleton.h
  skeleton/pose.h
  skeleton/forward_kinematics.h
  skeleton/generate_skeleton.h
  view/camera.h
  view/up_axis.h
  lod/branch_lod.h
  lod/lod_view.h
  lod/lod_budget.h
  lod/select_lod.h
  lod/tree_bounds.h
  mesh/mesh.h
  mesh/mesh_detail.h
  wind/animation_mode.h
  wind/wind_primitive.h
  animation/animation_params.h
  animation/species_response.h
  parallel/job_system.h
  parallel/thread_pool.h
  forest/forest_desc.h
  forest/forest.h
  forest/picking.h
  io/load_result.h
  io/species_io.h
  io/forest_io.h
  io/seed_pack.h
)
# In the source tree, <seedwood/…> names core/ itself, through a link in the build tree: the public
# headers are where they are documented, next to their sources, and read the same installed or not.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include/seedwood SYMBOLIC)
target_include_directories(seedwood_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32 and deflate of seed packs (core/io/seed_pack.h)
# meshoptimizer: the quantized vertices of the GPU path (core/mesh/packed_rest_mesh.h). Linked only: its
# MESHOPTIMIZER_API definition is for building the library itself, and its header is in the system path.
find_package(meshoptimizer REQUIRED)
# nlohmann-json is used inside the library only (io/json_reader.h is not installed): a consumer needs GLM
# and threads (and zlib and meshoptimizer at link time, for the static library), nothing else.
target_link_libraries(seedwood_core
  PUBLIC glm::glm Threads::Threads
  PRIVATE ZLIB::ZLIB $<LINK_ONLY:meshoptimizer::meshoptimizer> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:seedwood_warnings>)
# Determinism: results must not depend on whether the compiler fuses a*b+c into an FMA (GCC and Clang
# spell it -ffp-contract=off; MSVC does not contract under its default /fp:precise).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(seedwood_core PRIVATE -ffp-contract=off)
endif()
set_target_properties(seedwood_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)

# The version lives in version.h (semantic versioning, docs/runtime.md); the project's must agree.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/version.h _seedwood_version_lines REGEX "#define SEEDWOOD_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*PATCH ([0-9]+).*" "\\1.\\2.\\3" _seedwood_header_version "${_seedwood_version_lines}")
if(NOT _seedwood_header_version STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "core/version.h says ${_seedwood_header_version}, the project ${PROJECT_VERSION}")
endif()

# Installable SDK: `cmake --install` puts libseedwood_core.a, the public headers under include/seedwood/,
# a CMake package (find_package(seedwood) → seedwood::core) and a pkg-config file for game runtimes.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS seedwood_core EXPORT seedwoodTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(header IN LISTS SEEDWOOD_PUBLIC_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/seedwood/${dir})
endforeach()
install(EXPORT seedwoodTargets NAMESPACE seedwood:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seedwood)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfig.cmake
     "include(CMakeFindDependencyMacro)\nfind_dependency(glm)\nfind_dependency(Threads)\nfind_dependency(ZLIB)\nfind_dependency(meshoptimizer)\n"
     "include(\${CMAKE_CURRENT_LIST_DIR}/seedwoodTargets.cmake)\n")
# 0.x: a minor release may break the API, so a consumer asking for 0.1 accepts 0.1.z only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/seedwoodConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/seedwood)
file(RELATIVE_PATH SEEDWOOD_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/seedwood.pc.in ${CMAKE_CURRENT_BINARY_DIR}/seedwood.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/seedwood.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
