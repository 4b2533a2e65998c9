# seedwood_bench: the benchmark suite beside the runtime (docs/performance.md). The scripted walk and what
# `seedwood bench` reports, on seedwood_core alone (its public face, and the internal headers named where
# they are included) and nlohmann-json for the reports. Not installed with the SDK: it is a tool, not runtime.
# The source list is the table of contents.
add_library(seedwood_bench STATIC
  walk.cpp
  tile_forest.cpp
  nearest_tree.cpp
  median.cpp
  process_memory.cpp
  run_walk.cpp
  walk_report.cpp
  gpu_comparison.cpp
  copy_bandwidth.cpp
  forest_physics_cost.cpp
  generation_report.cpp
  bench_settings.cpp
  bench_memory.cpp
  bench_gpu_path.cpp
  bench_forest.cpp
)
add_library(seedwood::bench ALIAS seedwood_bench)
# Included as "bench/…", through a link in the build tree (as core's <seedwood/…>).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include/bench SYMBOLIC)
target_include_directories(seedwood_bench PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(seedwood_bench PUBLIC seedwood_core nlohmann_json::nlohmann_json PRIVATE seedwood_warnings)
