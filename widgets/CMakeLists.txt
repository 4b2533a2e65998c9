# seedwood_widgets: reusable Dear ImGui widgets over core values. Depends on core, never on the editor.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(seedwood_widgets STATIC
  edit_result.cpp
  param_slider.cpp
  param_steps.cpp
  reset_species.cpp
  randomize_species.cpp
  species_panel.cpp
  tree_editor.cpp
  wind_editor.cpp
  label_placer.cpp
  map_view.cpp
  plot_history.cpp
  ui_probe.cpp
)
add_library(seedwood::widgets ALIAS seedwood_widgets)
target_include_directories(seedwood_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(seedwood_widgets PUBLIC seedwood_core PkgConfig::IMGUI PRIVATE seedwood_warnings)
