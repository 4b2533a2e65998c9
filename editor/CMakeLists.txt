# seedwood_editor_lib: renderer (GL 3.3 core through glad), offscreen OSMesa context, GLFW + ImGui window.
# The `seedwood` executable is editor/main.cpp + cli/ on top of it; tests link the library.
# Why things are built the way they are: docs/architecture.md, "Building Dear ImGui, GLFW and OSMesa into one binary".

find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glfw3 3.3 REQUIRED)

# --- GL loader: glad 2, generated at configure time from the Khronos XML shipped with python3-glad (no network).
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(SEEDWOOD_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
if(NOT EXISTS ${SEEDWOOD_GLAD_DIR}/src/gl.c OR NOT EXISTS ${SEEDWOOD_GLAD_DIR}/include/glad/gl.h)
  message(STATUS "Generating the GL 3.3 core loader with glad into ${SEEDWOOD_GLAD_DIR}")
  execute_process(
    COMMAND ${GLAD_EXECUTABLE} --reproducible --quiet --api gl:core=3.3 --out-path ${SEEDWOOD_GLAD_DIR} c
    RESULT_VARIABLE glad_result
    ERROR_VARIABLE glad_error)
  if(NOT glad_result EQUAL 0 OR NOT EXISTS ${SEEDWOOD_GLAD_DIR}/src/gl.c)
    message(FATAL_ERROR "glad failed (${glad_result}): ${glad_error}")
  endif()
endif()

add_library(seedwood_glad STATIC ${SEEDWOOD_GLAD_DIR}/src/gl.c)
target_include_directories(seedwood_glad SYSTEM PUBLIC ${SEEDWOOD_GLAD_DIR}/include)

# --- Our own build of ImGui's OpenGL3 backend, loading GL through glad (the archive's copy goes through GLX).
set(SEEDWOOD_IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${SEEDWOOD_IMGUI_GL3_SOURCE})
  message(FATAL_ERROR "missing ${SEEDWOOD_IMGUI_GL3_SOURCE} (package libimgui-dev)")
endif()
set_source_files_properties(${SEEDWOOD_IMGUI_GL3_SOURCE} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  INCLUDE_DIRECTORIES /usr/include/imgui/backends
  COMPILE_OPTIONS "-include;glad/gl.h;-w")  # third-party code: not held to our warning set

# --- glTF export (tinygltf, header-only from libtinygltf-dev): trees with their wind data, docs/export.md.
# The model only; writing the file (export/gltf_export.cpp, atomic save) is in the editor library.
add_library(seedwood_export STATIC
  export/export_mesh.cpp
  export/export_lod.cpp
  export/branch_wind.cpp
  export/steady_wind.cpp
  export/bake_textures.cpp
  export/gltf_model.cpp
  export/gltf_read_back.cpp
  export/tinygltf_impl.cpp
)
set_source_files_properties(export/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")  # third-party code
target_include_directories(seedwood_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seedwood_export PUBLIC seedwood_core PkgConfig::STB PRIVATE seedwood_warnings)

# --- The editor library. The source list is the table of contents.
add_library(seedwood_editor_lib STATIC
  platform/atomic_file.cpp
  platform/process_identity.cpp
  export/gltf_export.cpp
  render/shaders.cpp
  render/link_program.cpp
  render/renderer.cpp
  render/read_framebuffer.cpp
  render/offscreen_context.cpp
  render/image_io.cpp
  render/render_to_png.cpp
  app/camera_controls.cpp
  app/document.cpp
  app/export_pack.cpp
  app/background_task.cpp
  app/export_job.cpp
  app/file_browser.cpp
  app/history.cpp
  app/clock.cpp
  app/scene_cache.cpp
  app/open_job.cpp
  app/autosave.cpp
  app/recent_files.cpp
  app/shortcuts.cpp
  app/help_menu.cpp
  app/scene_lines.cpp
  app/viewport_target.cpp
  app/theme.cpp
  app/app.cpp
  app/layout.cpp
  app/main_menu.cpp
  app/outliner_panel.cpp
  app/species_window.cpp
  app/thumbnail_renderer.cpp
  app/variation_gallery.cpp
  app/preset_browser.cpp
  app/plots_window.cpp
  app/walk_mode.cpp
  app/viewport_wind.cpp
  app/branch_mode_overlay.cpp
  app/stiffness_overlay.cpp
  app/apply_authoring_edits.cpp
  app/scatter_trees.cpp
  app/species_menu.cpp
  app/inspector_panel.cpp
  app/viewport_panel.cpp
  app/map_panel.cpp
  app/timeline_panel.cpp
  app/render_settings_panel.cpp
  app/status_bar.cpp
  app/message_modal.cpp
  app/window.cpp
  app/headless_host.cpp
  app/script/item_registry.cpp
  app/script/document_json.cpp
  app/script/script.cpp
  app/script/script_runner.cpp
  export/export_gltf_window.cpp
  ${SEEDWOOD_IMGUI_GL3_SOURCE}
)
add_library(seedwood::editor ALIAS seedwood_editor_lib)
# The preset browser also finds the source tree's presets when run from elsewhere (tests, an installed build).
set_source_files_properties(app/preset_browser.cpp PROPERTIES COMPILE_DEFINITIONS SEEDWOOD_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
target_include_directories(seedwood_editor_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seedwood_editor_lib
  PUBLIC seedwood_core seedwood_export seedwood_glad PkgConfig::IMGUI glfw PkgConfig::OSMESA PkgConfig::STB
  PRIVATE seedwood_warnings)
if(TARGET seedwood_widgets)
  target_link_libraries(seedwood_editor_lib PUBLIC seedwood_widgets)
endif()

# --- The executable: main.cpp is one line; cli/ holds one file per subcommand.
add_executable(seedwood
  main.cpp
  cli/command_line.cpp
  cli/editor_command.cpp
  cli/render_command.cpp
  cli/info_command.cpp
  cli/validate_command.cpp
  cli/format_command.cpp
  cli/docs_command.cpp
  cli/pack_command.cpp
  cli/simulate_command.cpp
  cli/bench_command.cpp
  cli/export_gltf_command.cpp
)
find_package(CLI11 REQUIRED)
target_link_libraries(seedwood PRIVATE seedwood_editor_lib seedwood_bench CLI11::CLI11 seedwood_warnings)
target_compile_definitions(seedwood PRIVATE SEEDWOOD_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
