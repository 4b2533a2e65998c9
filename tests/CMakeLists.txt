find_package(GTest REQUIRED)
include(GoogleTest)

# Core suites: link the runtime, exactly as a game would, and the bench library beside it (bench/: the walk
# the forest tests share, tests/core/forest_walk.h; its own tests in bench/).
add_executable(seedwood_core_tests
  core/rng_test.cpp
  core/noise_test.cpp
  core/skeleton_test.cpp
  core/mesh_test.cpp
  core/gpu_path_test.cpp
  core/gpu_forest_test.cpp
  core/wind_test.cpp
  core/animation_procedural_test.cpp
  core/animation_physics_test.cpp
  core/animation_hybrid_test.cpp
  core/animation_property_test.cpp
  core/forest_test.cpp
  core/forest_perf_test.cpp
  core/forest_memory_test.cpp
  core/lod_test.cpp
  core/validate_test.cpp
  core/io_test.cpp
  core/preset_test.cpp
  core/loader_mutation_test.cpp
  core/hostile_input_test.cpp
  core/fuzz_regression_test.cpp
  core/species_binary_test.cpp
  core/curated_seeds_test.cpp
  core/species_physics_test.cpp
  core/wind_field_table_test.cpp
  core/pack_test.cpp
  core/runtime_api_test.cpp
  bench/walk_test.cpp
  bench/walk_report_test.cpp
  bench/run_walk_test.cpp
)
target_link_libraries(seedwood_core_tests PRIVATE seedwood_core seedwood_bench GTest::gtest_main seedwood_warnings)
target_include_directories(seedwood_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seedwood_core_tests PRIVATE
  SEEDWOOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEEDWOOD_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
gtest_discover_tests(seedwood_core_tests DISCOVERY_TIMEOUT 60)

# Micro-benchmarks (Google Benchmark): built by default, never run by ctest (timings are not tests).
# Run: <build>/tests/seedwood_microbench
find_package(benchmark REQUIRED)
add_executable(seedwood_microbench
  bench/pipeline_bench.cpp
  bench/memcpy_bench.cpp
)
target_link_libraries(seedwood_microbench PRIVATE seedwood_core seedwood_bench benchmark::benchmark_main seedwood_warnings)

# Render and command-line tests need the editor library (OSMesa); skipped in core-only builds.
if(TARGET seedwood_editor_lib)
  add_executable(seedwood_editor_tests
    editor/render_test.cpp
    editor/cli_test.cpp
    editor/ui_test.cpp
    editor/atomic_file_test.cpp
    editor/hostile_cli_test.cpp
    editor/workflow_test.cpp
    editor/layout_test.cpp
    editor/authoring_test.cpp
    editor/gltf_export_test.cpp
    editor/gltf_shader_test.cpp
    editor/export_pack_test.cpp
    editor/file_browser_test.cpp
    editor/export_job_test.cpp
  )
  target_link_libraries(seedwood_editor_tests PRIVATE seedwood_editor_lib GTest::gtest_main seedwood_warnings)
  target_compile_definitions(seedwood_editor_tests PRIVATE
    SEEDWOOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEEDWOOD_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets"
    SEEDWOOD_EXE="$<TARGET_FILE:seedwood>")
  add_dependencies(seedwood_editor_tests seedwood)
  gtest_discover_tests(seedwood_editor_tests DISCOVERY_TIMEOUT 60)
endif()

# The installed SDK builds a consumer that generates the golden oak (tests/core/preset_test.cpp).
add_test(NAME Sdk.InstalledCoreGeneratesTheGoldenOak
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk_check
          "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk/check_sdk.cmake)

# examples/forest_walk, built against the installed package, draws the forest `seedwood render` draws.
if(TARGET seedwood)
  add_executable(seedwood_image_coverage sdk/image_coverage.cpp)
  target_link_libraries(seedwood_image_coverage PRIVATE stb)  # libstb-dev: stb_image
  add_test(NAME Sdk.ForestWalkExampleDrawsWhatRenderDraws
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_check -DSEEDWOOD=$<TARGET_FILE:seedwood>
            -DCOVERAGE=$<TARGET_FILE:seedwood_image_coverage> -DFOREST=${PROJECT_SOURCE_DIR}/presets/forests/grove.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk/check_example.cmake)
endif()

# libFuzzer target over every loader (needs clang): -DSEEDWOOD_BUILD_FUZZERS=ON.
# libFuzzer targets, one per loader (clang only): -DSEEDWOOD_BUILD_FUZZERS=ON; tools/fuzz builds
# and runs every seedwood_add_fuzzer line below (what each checks: fuzz/fuzz_checks.h).
option(SEEDWOOD_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(SEEDWOOD_BUILD_FUZZERS)
  function(seedwood_add_fuzzer name source)  # further arguments: sources compiled in with it
    add_executable(seedwood_fuzz_${name} ${source} ${ARGN})
    target_include_directories(seedwood_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(seedwood_fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(seedwood_fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(seedwood_fuzz_${name} PRIVATE seedwood_core)
  endfunction()
  seedwood_add_fuzzer(species_json fuzz/fuzz_species_json.cpp)
  seedwood_add_fuzzer(forest_json fuzz/fuzz_forest_json.cpp)
  seedwood_add_fuzzer(species_binary fuzz/fuzz_species_binary.cpp)
  seedwood_add_fuzzer(loaders fuzz/fuzz_loaders.cpp)
  seedwood_add_fuzzer(pack fuzz/fuzz_pack.cpp)
  # The editor's script parser alone (the editor is not built here): editor/app/script/script.cpp needs
  # core and GLFW's key-code header only.
  seedwood_add_fuzzer(editor_script fuzz/fuzz_editor_script.cpp ${PROJECT_SOURCE_DIR}/editor/app/script/script.cpp)
  target_include_directories(seedwood_fuzz_editor_script PRIVATE ${PROJECT_SOURCE_DIR}/editor)
  # Recovery files: the reader with the document code it needs (no GL, no ImGui either).
  seedwood_add_fuzzer(recovery fuzz/fuzz_recovery.cpp ${PROJECT_SOURCE_DIR}/editor/app/autosave.cpp
    ${PROJECT_SOURCE_DIR}/editor/app/document.cpp ${PROJECT_SOURCE_DIR}/editor/app/script/document_json.cpp
    ${PROJECT_SOURCE_DIR}/editor/platform/atomic_file.cpp ${PROJECT_SOURCE_DIR}/editor/platform/process_identity.cpp)
  target_include_directories(seedwood_fuzz_recovery PRIVATE ${PROJECT_SOURCE_DIR}/editor)
endif()
