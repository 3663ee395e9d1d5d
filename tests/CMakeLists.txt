find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs with the validation layer on, lavapipe's raster threads bounded, and a private runtime dir.
set(SHADELAB_TEST_ENV
  "SHADELAB_VALIDATION=1"
  "LP_NUM_THREADS=2"
  "XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime"
  "SHADELAB_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
  "SHADELAB_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/out")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime ${CMAKE_CURRENT_BINARY_DIR}/out)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# CPU-only tests: lighting oracle, meshes, normals, OBJ, scene reader, images.
add_executable(shadelab_unit_tests
  test_lighting.cpp
  test_primitives.cpp
  test_normals.cpp
  test_obj.cpp
  test_scene.cpp
  test_image.cpp
  test_glsl.cpp)
target_link_libraries(shadelab_unit_tests PRIVATE shadelab_core GTest::gtest_main)
gtest_discover_tests(shadelab_unit_tests PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS unit)

# Readback tests: render on the Vulkan device (lavapipe) and compare every pixel with the CPU oracle.
add_executable(shadelab_gpu_tests test_readback.cpp gpu_test_env.cpp)
target_link_libraries(shadelab_gpu_tests PRIVATE shadelab_core GTest::gtest)
gtest_discover_tests(shadelab_gpu_tests PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS gpu)

# The command line: exit codes, messages, the PNG written.
include(cli_tests.cmake)

# The viewer: its CPU parts, and screenshots under Xvfb compared with `shadelab render`.
include(view_tests.cmake)
