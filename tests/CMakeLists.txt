find_package(GTest REQUIRED)
include(GoogleTest)

# Core suites: link the runtime alone, exactly as a game would.
add_executable(seedwood_core_tests
  core/rng_test.cpp
  core/noise_test.cpp
  core/skeleton_test.cpp
  core/mesh_test.cpp
  core/wind_test.cpp
  core/animation_procedural_test.cpp
  core/animation_physics_test.cpp
  core/animation_hybrid_test.cpp
  core/forest_test.cpp
  core/lod_test.cpp
  core/validate_test.cpp
  core/io_test.cpp
)
target_link_libraries(seedwood_core_tests PRIVATE seedwood_core GTest::gtest_main seedwood_warnings)
target_compile_definitions(seedwood_core_tests PRIVATE
  SEEDWOOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEEDWOOD_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
gtest_discover_tests(seedwood_core_tests DISCOVERY_TIMEOUT 60)
