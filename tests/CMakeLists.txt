find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs with the validation layer on, lavapipe's raster threads bounded, and a private runtime dir.
set(SHADELAB_TEST_ENV
  "SHADELAB_VALIDATION=1"
  "LP_NUM_THREADS=2"
  "XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime"
  "SHADELAB_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
  "SHADELAB_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/out")
# Under the asan preset the CLI tests check memory errors but not leaks: with the validation layer
# loaded, LeakSanitizer reports 112 bytes from inside the layer that its fast unwinder cannot attribute
# (and full unwinding deadlocks with the layer's threads). The GPU test binary says the same through
# __asan_default_options; the CPU-only unit tests keep leak checking.
list(APPEND SHADELAB_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime ${CMAKE_CURRENT_BINARY_DIR}/out)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# CPU-only tests: lighting oracle, meshes, normals, OBJ, scene reader, framing, images.
add_executable(shadelab_unit_tests
  test_lighting.cpp
  test_primitives.cpp
  test_normals.cpp
  test_obj.cpp
  test_scene.cpp
  test_image.cpp
  test_metrics.cpp
  test_compare_cpu.cpp
  test_timing.cpp
  test_size.cpp
  test_auto_tessellation.cpp
  test_glsl.cpp
  test_flat_mesh.cpp
  test_back_faces.cpp
  test_optimize.cpp
  test_lod.cpp
  test_probe.cpp
  test_bench.cpp
  test_framing.cpp
  test_files.cpp)
target_link_libraries(shadelab_unit_tests PRIVATE shadelab_core GTest::gtest_main)
# The bounded GLSL compiler (tests/test_glsl.cpp) runs shadelab itself as its child.
target_compile_definitions(shadelab_unit_tests PRIVATE SHADELAB_EXE="$<TARGET_FILE:shadelab>")
add_dependencies(shadelab_unit_tests shadelab)
# CMake 3.25's gtest_discover_tests flattens a list-valued ENVIRONMENT, so only its first entry would
# arrive: the test binaries set their own environment instead (gpu_test_env.cpp), and find their data
# beside their sources.
gtest_discover_tests(shadelab_unit_tests PROPERTIES LABELS unit)

# Readback tests: render on the Vulkan device (lavapipe) and compare every pixel with the CPU oracle.
add_executable(shadelab_gpu_tests test_readback.cpp test_stability.cpp test_reference.cpp test_compare.cpp test_detail.cpp test_bench_gpu.cpp
  test_device_limits.cpp test_probe_gpu.cpp test_metrics_pass.cpp test_pipeline_store.cpp oracle_check.cpp gpu_test_env.cpp)
# shadelab_view for the viewer's heat map on the CPU (view/heatmap.h), the oracle of its compute shader.
target_link_libraries(shadelab_gpu_tests PRIVATE shadelab_core shadelab_view GTest::gtest)
# Each test binary is built as a unity build, in batches of 8 files: they share GoogleTest's, GLM's and
# Vulkan's headers, which are most of each file's compile. The libraries stay file by file, which the
# mutation harness needs (tools/mutation_test.py rebuilds the one file it mutates).
set_target_properties(shadelab_unit_tests shadelab_gpu_tests PROPERTIES UNITY_BUILD ON)
# Four processes of gtest's own sharding (each runs every fourth test), not a process per test: each
# process creates a Vulkan instance and device with the validation layer (0.2-0.4 s), which was over
# three quarters of these tests' time when each of the 142 had a process of its own (59 s of CPU against
# 11 s for the tests themselves). Sharding covers every test by construction, new ones included; a
# failure names its test in the output. One test alone: `build/tests/shadelab_gpu_tests --gtest_filter=NAME`.
set(SHADELAB_GPU_SHARDS 4)
math(EXPR last_shard "${SHADELAB_GPU_SHARDS} - 1")
foreach(shard RANGE ${last_shard})
  add_test(NAME gpu.shard${shard} COMMAND shadelab_gpu_tests)
  # COST 40: among the first to start on a fresh clone (a shard takes 30-90 s under the asan preset).
  set_tests_properties(gpu.shard${shard} PROPERTIES LABELS gpu COST 40
    ENVIRONMENT "GTEST_TOTAL_SHARDS=${SHADELAB_GPU_SHARDS};GTEST_SHARD_INDEX=${shard}")
endforeach()

# The command line: exit codes, messages, the PNG written.
include(cli_tests.cmake)
include(bad_input_tests.cmake)

# The viewer: its CPU parts, and screenshots under Xvfb compared with `shadelab render`.
include(view_tests.cmake)
