# `shadelab view`: CPU tests of its parts, and scripted screenshots under a private Xvfb server.
add_executable(shadelab_view_tests test_view.cpp)
target_link_libraries(shadelab_view_tests PRIVATE shadelab_view GTest::gtest_main)
gtest_discover_tests(shadelab_view_tests PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS unit)

add_executable(png_compare png_compare.cpp)
target_link_libraries(png_compare PRIVATE PkgConfig::STB)

set(VIEW_SCREENSHOT ${CMAKE_CURRENT_SOURCE_DIR}/view_screenshot.sh)
set(VIEW_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
function(view_test name mode size)
  add_test(NAME view.${name}
           COMMAND ${VIEW_SCREENSHOT} ${mode} $<TARGET_FILE:shadelab> $<TARGET_FILE:png_compare> ${VIEW_OUT} view-${name} ${size} ${ARGN})
  set_tests_properties(view.${name} PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view TIMEOUT 60)
endfunction()

# The scripted picture with --hide-ui is the headless render's, within the readback tolerance.
view_test(matches_render_default hide 200x150)
view_test(matches_render_two_lights hide 160x120 ${CMAKE_SOURCE_DIR}/scenes/two_lights.json)
view_test(matches_render_obj hide 128x128 ${CMAKE_CURRENT_SOURCE_DIR}/data/icosahedron.obj)
# "detail": "auto" chooses the same level in both (the viewer from its chain, render without one).
view_test(matches_render_detail_auto hide 160x120 ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/icosphere_auto.json)
# The term view: one term alone equals the scene whose lights have the other terms' colours at 0.
view_test(term_diffuse term 160x120 diffuse ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/terms_diffuse_only.json)
view_test(term_specular term 160x120 specular ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/terms_specular_only.json)
# Split view: each half is the headless render of its variant.
view_test(split_flat_phong split 160x120 flat ${CMAKE_SOURCE_DIR}/scenes/highlight.json)
# Saved settings: render of the file the viewer saved draws the viewer's picture (an OBJ, framed).
view_test(saved_scene_renders_the_same save 128x96 ${CMAKE_CURRENT_SOURCE_DIR}/data/icosahedron.obj)
view_test(saved_scene_two_lights save 128x96 ${CMAKE_SOURCE_DIR}/scenes/two_lights.json)
view_test(saved_scene_detail_auto save 160x120 ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/icosphere_auto.json)
# Show edges: the wireframe overlay draws, over the object only.
view_test(edges_torus edges 160x120 ${CMAKE_SOURCE_DIR}/scenes/torus.json)
# The heat map of coarse flat shading against fine Phong: the object lights up, the background stays black.
view_test(heat_flat heat 160x120 ${CMAKE_SOURCE_DIR}/scenes/highlight.json --shading flat)
# With the panel: drawn where it is, the scene untouched elsewhere, and no validation message.
view_test(ui_panel ui 640x480)

# Without a display: one clear line and exit code 1, whatever the machine running the tests has.
add_test(NAME view.no_display
         COMMAND ${CLI_EXPECT} 1 "no display: set DISPLAY or use shadelab render"
                 env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:shadelab> view --frames 1)
set_tests_properties(view.no_display PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view)

# Hot reload: a broken shader is reported and the last good pipeline keeps drawing.
add_test(NAME view.hot_reload_survives_broken_shader
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_run.sh ${CMAKE_CURRENT_SOURCE_DIR}/view_reload.sh
                 $<TARGET_FILE:shadelab> $<TARGET_FILE:png_compare> ${CMAKE_SOURCE_DIR}/shaders ${VIEW_OUT})
set_tests_properties(view.hot_reload_survives_broken_shader PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view TIMEOUT 150)

# Resizing: the window is resized twice while the viewer runs; its last picture is render's at the new size.
find_package(X11 REQUIRED)
add_executable(x11_input x11_input.cpp)
target_link_libraries(x11_input PRIVATE X11::X11)
add_test(NAME view.resize
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_run.sh ${CMAKE_CURRENT_SOURCE_DIR}/view_resize.sh
                 $<TARGET_FILE:shadelab> $<TARGET_FILE:png_compare> $<TARGET_FILE:x11_input> ${VIEW_OUT})
set_tests_properties(view.resize PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view TIMEOUT 60)

# Mouse and keys: orbit, zoom, pan, S, F12 and Esc, checked through the saved scene and the screenshot;
# and a point light dragged by its marker.
function(view_input_test name scene unchanged region view_arg)
  add_test(NAME view.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_run.sh ${CMAKE_CURRENT_SOURCE_DIR}/view_input.sh
                   $<TARGET_FILE:shadelab> $<TARGET_FILE:png_compare> $<TARGET_FILE:x11_input>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/${scene} ${VIEW_OUT} view-${name} ${unchanged} ${region} ${view_arg} ${ARGN})
  set_tests_properties(view.${name} PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view TIMEOUT 60)
endfunction()
view_input_test(mouse_and_keys view_input.json "\"eye\": [0.0, 0.0, 3.0]" 350:170:130:190 -
                drag 1 400 180 460 200 scroll 2 420 180 drag 3 420 300 440 310)
# The light at (0.5, 0.2, 1.6) shows at pixel (395, 118) of 480x360 from the default camera.
view_input_test(drag_light view_light.json "\"position\": [0.5, 0.2, 1.6]" 350:170:130:190 - drag 1 395 118 440 150)
# The split divider dragged from the middle (x 240) to x 400: between them the left variant (the
# saved scene's) now shows. The scene does not change, so no text has to go.
view_input_test(drag_divider view_input.json "(nothing)" 300:40:90:300 --split=flat drag 1 240 200 400 200)
# A window larger than the device can draw is refused by name before it opens: X11 would have taken
# 100000 mod 65536 and the swapchain would have gone past the device's limits.
add_test(NAME view.too_large_window
         COMMAND ${CLI_EXPECT} 2 "--size 100000x10: each side must be between 1 and"
                 ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_run.sh $<TARGET_FILE:shadelab> view --size 100000x10 --frames 1)
set_tests_properties(view.too_large_window PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view TIMEOUT 60)
# --shaders names a folder to hot-reload from; one that is no folder, or lacks the lighting model, is
# refused before any window opens.
add_test(NAME view.shaders_not_a_folder COMMAND ${CLI_EXPECT} 2 "--shaders ${CMAKE_SOURCE_DIR}/README.md: not a folder"
                 $<TARGET_FILE:shadelab> view --shaders ${CMAKE_SOURCE_DIR}/README.md --frames 1)
add_test(NAME view.shaders_without_lighting COMMAND ${CLI_EXPECT} 2 "scenes: no lighting.glsl there"
                 $<TARGET_FILE:shadelab> view --shaders ${CMAKE_SOURCE_DIR}/scenes --frames 1)
set_tests_properties(view.shaders_not_a_folder view.shaders_without_lighting PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS view)
