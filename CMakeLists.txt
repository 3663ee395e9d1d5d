cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SHADELAB_TESTS "Build the test suite" ON)
option(SHADELAB_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Shaders.cmake)

find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(glslang CONFIG REQUIRED)  # after Threads, which its config needs
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(ZLIB REQUIRED)                           # stb_image_write's deflate (src/image/image.cpp)
find_package(glfw3 REQUIRED)                          # the viewer's window
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's libimgui-dev 1.86, with its backends
find_package(meshoptimizer CONFIG REQUIRED)

# GLSL -> SPIR-V at build time, embedded in the binary. Each fragment shader is also built with
# WRITE_ID, which adds the primitive-ID attachment the oracle tests read, and each variant with PROBE,
# which records the lighting probe's pixel (shaders/probe.glsl; Phong's vertex shader needs no change).
shadelab_add_shaders(shadelab_shaders
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders
  MODULES
    flat.vert flat.frag flat.frag:WRITE_ID flat.vert:PROBE flat.frag:PROBE
    gouraud.vert gouraud.frag gouraud.frag:WRITE_ID gouraud.vert:PROBE gouraud.frag:PROBE
    phong.vert phong.frag phong.frag:WRITE_ID phong.frag:PROBE
    reference.vert reference.frag reference.frag:WRITE_ID
    edges.vert edges.frag  # the viewer's wireframe overlay
    metrics_error.comp metrics_peak.comp metrics_centroid.comp metrics_reduce.comp view_heat_map.comp)  # src/gpu/metrics_pass.h

# What reads user input (scene files, meshes), apart from the GPU, so that the fuzzers link only this.
add_library(shadelab_input STATIC
  src/scene/scene.cpp
  src/scene/json_text.cpp
  src/scene/scene_json.cpp
  src/mesh/primitives.cpp
  src/mesh/normals.cpp
  src/mesh/obj.cpp
  src/mesh/lod.cpp)
target_include_directories(shadelab_input PUBLIC src)
target_compile_definitions(shadelab_input PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(shadelab_input PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer)
shadelab_warnings(shadelab_input)

# Scene -> meshes with normals and matrices, apart from the GPU too: what both renderers draw, and
# what the third fuzzer prepares.
add_library(shadelab_prepare STATIC
  src/render/prepare.cpp
  src/render/scene_bounds.cpp
  src/render/auto_tessellation.cpp
  src/render/auto_detail.cpp
  src/scene/transforms.cpp
  src/mesh/optimize.cpp)
target_link_libraries(shadelab_prepare PUBLIC shadelab_input PRIVATE meshoptimizer::meshoptimizer)
shadelab_warnings(shadelab_prepare)

add_library(shadelab_core STATIC
  src/util/atomic_file.cpp
  src/util/output_folder.cpp
  src/util/interrupt.cpp
  src/shading/lighting.cpp
  src/shading/oracle.cpp
  src/shading/probe.cpp
  src/shading/probe_report.cpp
  src/image/image.cpp
  src/image/metrics.cpp
  src/gpu/context.cpp
  src/gpu/resources.cpp
  src/gpu/pipelines.cpp
  src/gpu/pipeline_store.cpp
  src/gpu/scene_gpu.cpp
  src/gpu/frame.cpp
  src/gpu/glsl_compiler.cpp
  src/gpu/glsl_child.cpp
  src/gpu/shader_source.cpp
  src/gpu/metrics_pass.cpp
  src/mesh/back_faces.cpp
  src/render/renderer.cpp
  src/render/gpu_probe.cpp
  src/compare/reference.cpp
  src/compare/scenes.cpp
  src/compare/sweep.cpp
  src/compare/results.cpp
  src/compare/timing.cpp
  src/scene/scene_write.cpp
  src/bench/bench.cpp
  src/bench/glmark2.cpp
  src/bench/threads.cpp
  src/util/size.cpp
  src/util/tool_script.cpp)
target_include_directories(shadelab_core PUBLIC src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_include_directories(shadelab_core SYSTEM PRIVATE ${STB_INCLUDE_DIRS})  # stb_image_write is compiled in image.cpp; its warnings are its own
# Where `compare` and `bench` find tools/charts.py and tools/bench_chart.py (SHADELAB_CHARTS and
# SHADELAB_BENCH_CHART override them at run time).
set_source_files_properties(src/util/tool_script.cpp PROPERTIES COMPILE_DEFINITIONS "SHADELAB_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")
target_link_libraries(shadelab_core
  PUBLIC shadelab_prepare Vulkan::Vulkan CLI11::CLI11
  PRIVATE shadelab_shaders
    glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits ZLIB::ZLIB Threads::Threads
    meshoptimizer::meshoptimizer)
shadelab_warnings(shadelab_core)
# glslang is built without RTTI, so UBSan's vptr check (in the asan preset) cannot see its types.
set_source_files_properties(src/gpu/glsl_compiler.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)

# The viewer (`shadelab view`): the window, swapchain and ImGui overlay around the shared frame, the
# panel, the camera, hot reload, the heat map and the levels of detail.
add_library(shadelab_view STATIC
  src/gpu/swapchain.cpp
  src/gpu/edges.cpp
  src/gpu/imgui_overlay.cpp
  src/view/camera.cpp
  src/view/reload.cpp
  src/view/heatmap.cpp
  src/view/detail.cpp
  src/view/keys.cpp
  src/view/window.cpp
  src/view/ui.cpp
  src/view/renderers.cpp
  src/view/probe_view.cpp
  src/view/viewer.cpp)
target_link_libraries(shadelab_view PUBLIC shadelab_core PRIVATE glfw PkgConfig::IMGUI)
# Hot reload watches the source tree's shaders/ by default (--shaders overrides).
target_compile_definitions(shadelab_view PRIVATE SHADELAB_SHADER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
shadelab_warnings(shadelab_view)

# The commands: main.cpp and one file for each.
add_executable(shadelab
  src/app/main.cpp
  src/app/render_command.cpp
  src/app/compare_command.cpp
  src/app/bench_command.cpp
  src/app/view_command.cpp
  src/util/allocator.cpp)
target_compile_definitions(shadelab PRIVATE "SHADELAB_VERSION=\"${PROJECT_VERSION}\"")
# Every command's file includes CLI11, which is header-only: as one translation unit the five are
# compiled in about 25 CPU-s at -O2, against 70 one by one.
set_target_properties(shadelab PROPERTIES UNITY_BUILD ON)
target_link_libraries(shadelab PRIVATE shadelab_core shadelab_view)
shadelab_warnings(shadelab)
install(TARGETS shadelab RUNTIME DESTINATION bin)

# The man page, shadelab(1), made by Debian's help2man from the program's own --help and each command's
# (laid out by tools/man_help.py), and the bash completion, made from the same (tools/bash_completion.py):
# both at build time, from the binary, so that neither can disagree with it.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT shadelab.1
    COMMAND ${CMAKE_COMMAND} -E env SHADELAB=$<TARGET_FILE:shadelab>
            ${HELP2MAN} --no-info --include=${CMAKE_CURRENT_SOURCE_DIR}/tools/shadelab.h2m --output=shadelab.1
            ${CMAKE_CURRENT_SOURCE_DIR}/tools/man_help.py
    DEPENDS shadelab tools/man_help.py tools/shadelab.h2m VERBATIM)
  add_custom_target(shadelab_man ALL DEPENDS shadelab.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shadelab.1 DESTINATION share/man/man1)
else()
  message(STATUS "help2man not found: no man page (tools/install-deps.sh installs Debian's help2man)")
  add_custom_target(shadelab_man)  # nothing to make, so that the build presets that name it still work
endif()
add_custom_command(OUTPUT shadelab.bash
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/bash_completion.py $<TARGET_FILE:shadelab> shadelab.bash
  DEPENDS shadelab tools/bash_completion.py VERBATIM)
add_custom_target(shadelab_completion ALL DEPENDS shadelab.bash)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shadelab.bash DESTINATION share/bash-completion/completions RENAME shadelab)
install(FILES tools/charts.py DESTINATION share/shadelab)  # `shadelab compare` draws its charts with it
install(FILES tools/bench_chart.py DESTINATION share/shadelab)  # `shadelab bench` draws its charts with it
install(FILES tools/atomic_write.py DESTINATION share/shadelab)  # both scripts write their files through it

if(SHADELAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SHADELAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
