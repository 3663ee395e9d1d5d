# The command line as a user meets it: exit codes, one-line messages, the PNG and the statistics.
set(CLI_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.sh)
set(SCENES ${CMAKE_CURRENT_SOURCE_DIR}/data/scenes)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

function(cli_test name rc text)
  add_test(NAME cli.${name} COMMAND ${CLI_EXPECT} ${rc} "${text}" $<TARGET_FILE:shadelab> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
endfunction()
# The same, with one more variable (NAME=VALUE) in shadelab's environment.
function(cli_env_test name rc text variable)
  add_test(NAME cli.${name} COMMAND ${CLI_EXPECT} ${rc} "${text}" env ${variable} $<TARGET_FILE:shadelab> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
endfunction()

cli_test(default_scene 0 "" render --size 64x48 --output ${OUT}/cli-default.png)
cli_test(stats 0 "\"nan_pixels\": 0" render --size 64x64 --frames 3 --stats --output ${OUT}/cli-stats.png)
cli_test(obj_framed 0 "" render ${CMAKE_CURRENT_SOURCE_DIR}/data/icosahedron.obj --size 64x64 --shading flat --output ${OUT}/cli-obj.png)
cli_test(each_shading_flat 0 "\"shading\": \"flat\"" render --shading flat --stats --size 32x32 --output ${OUT}/cli-flat.png)
cli_test(device_by_name 0 "llvmpipe" render --device llvmpipe --stats --size 32x32 --output ${OUT}/cli-device.png)
cli_test(bad_shininess 2 "bad_shininess.json: objects[0].material.shininess: must be > 0" render ${SCENES}/bad_shininess.json)
cli_test(truncated_json 2 "truncated.json:2:1: parse error" render ${SCENES}/truncated.json)
cli_test(unknown_key 2 "unknown_key.json: camera.fovy: unknown key" render ${SCENES}/unknown_key.json)
cli_test(missing_scene 2 "no_such_scene.json: cannot read file" render ${SCENES}/no_such_scene.json)
cli_test(missing_obj 2 "missing_obj.json: objects[0].mesh.file: ${SCENES}/no_such_model.obj: no such file" render ${SCENES}/missing_obj.json)
cli_test(unknown_shading 2 "--shading toon: unknown shading" render --shading toon)
cli_test(zero_size 2 "--size 0x0" render --size 0x0)
cli_test(bad_size 2 "--size big" render --size big)
cli_test(huge_size 2 "--size 100000x100000" render --size 100000x100000)
# Within maxImageDimension2D, but 4 GiB of float colour target: refused by name before Vulkan is asked.
cli_test(too_large_target 2 "--size 16384x16384: its colour target needs 4096 MiB" render --size 16384x16384)
cli_test(unknown_flag 2 "--fast" render --fast)
cli_test(no_such_device 1 "--device 7: no such Vulkan device index (indices run from 0 to" render --device 7)
# An index past any integer type is no such device too, not an internal error.
cli_test(device_index_overflow 1 "no such Vulkan device index" render --device 99999999999999999999)
cli_test(version 0 "shadelab ${PROJECT_VERSION}" --version)
cli_test(unknown_command 2 "rneder: unknown command (render, compare, view, bench)" rneder)
# Each says what is wrong, where CLI11 alone would say only "A subcommand is required".
cli_test(option_before_command 2 "--frob: unknown option; options follow a command" --frob)
cli_test(no_command 2 "a command is required: render, compare, view or bench")
cli_test(unwritable_output 2 "cannot write PNG" render --size 16x16 --output /nonexistent-dir/x.png)
# A write that fails after the open (a full disk) is the environment's: exit 1, naming the file and why.
cli_test(output_disk_full 1 "/dev/full: cannot write PNG: No space left on device" render --size 16x16 --output /dev/full)

# Files replaced whole or not at all: a failed write (a file-size limit, a full tmpfs) keeps the old
# file for render, the viewer's save, compare and bench; a render killed with -9 leaves the old PNG or
# the complete new one.
add_test(NAME cli.write_failure_keeps_old COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/write_failure.sh $<TARGET_FILE:shadelab>
         ${CMAKE_CURRENT_SOURCE_DIR}/xvfb_run.sh ${CMAKE_SOURCE_DIR}/scenes/highlight.json ${OUT})
# COST: the longest tests start first on a fresh clone (ctest orders by the last run's times after that).
set_tests_properties(cli.write_failure_keeps_old PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli TIMEOUT 120 COST 30)
add_test(NAME cli.kill_during_write COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_write.sh $<TARGET_FILE:shadelab> ${OUT} 20 29)
set_tests_properties(cli.kill_during_write PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli TIMEOUT 120 COST 20)
# Ctrl-C and SIGTERM: compare and bench stop at the next configuration and write what is done, marked
# incomplete (exit 130, 143); --merge refuses such a shard; render leaves no temporary or partial file.
add_test(NAME cli.interrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:shadelab>
         ${CMAKE_SOURCE_DIR}/scenes/highlight.json ${OUT})
set_tests_properties(cli.interrupt PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli TIMEOUT 150 COST 20)
add_test(NAME cli.threads_identical COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threads_identical.sh $<TARGET_FILE:shadelab> ${OUT})
set_tests_properties(cli.threads_identical PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
# shadelab compare: a trimmed sweep with shards and a merge, a user variant, and its errors.
add_test(NAME cli.compare_trimmed_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_sweep.sh $<TARGET_FILE:shadelab> ${OUT}/compare
         ${CMAKE_SOURCE_DIR}/scenes/highlight.json ${CMAKE_SOURCE_DIR}/scenes/variants/normalized_phong.frag)
set_tests_properties(cli.compare_trimmed_sweep PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
# Progress: a line per scene into a pipe, the bar on a terminal, nothing with --quiet.
add_test(NAME cli.compare_progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_progress.sh $<TARGET_FILE:shadelab> ${OUT}/compare-progress
         ${CMAKE_SOURCE_DIR}/scenes/highlight.json ${CMAKE_SOURCE_DIR}/scenes/two_lights.json)
set_tests_properties(cli.compare_progress PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
cli_test(compare_broken_variant 2 "broken.frag:7:" compare --variant ${CMAKE_CURRENT_SOURCE_DIR}/data/variants/broken.frag --out ${OUT}/compare-broken)
# A --variant whose #defines double at each level: one line past the run-time compiler's bound, within
# seconds (the bound lowered to 160 MiB, or to 2 s), where it once took 17 GB until killed.
cli_env_test(compare_variant_too_large 2 "too_large.frag: shader too large to compile (more than 160 MiB of memory"
         SHADELAB_GLSL_LIMITS=160,30 compare --variant ${CMAKE_CURRENT_SOURCE_DIR}/data/variants/too_large.frag --out ${OUT}/compare-bad)
cli_env_test(compare_variant_too_slow 2 "too_large.frag: shader too large to compile (more than 2 s"
         SHADELAB_GLSL_LIMITS=65536,2 compare --variant ${CMAKE_CURRENT_SOURCE_DIR}/data/variants/too_large.frag --out ${OUT}/compare-bad)
cli_env_test(compare_bad_glsl_limits 2 "SHADELAB_GLSL_LIMITS=lots: expected MIB,SECONDS"
         SHADELAB_GLSL_LIMITS=lots compare --variant ${CMAKE_CURRENT_SOURCE_DIR}/data/variants/broken.frag --out ${OUT}/compare-bad)
cli_test(compare_unknown_shading 2 "--shading toon" compare --shading toon --out ${OUT}/compare-bad)
cli_test(compare_bad_shard 2 "--shard 2/2" compare --shard 2/2 --out ${OUT}/compare-bad)
# A list of only commas names no level: refused by name before anything is swept.
cli_test(compare_no_levels 2 "--tessellations ,: no level given" compare --tessellations , --out ${OUT}/compare-bad)
cli_test(compare_level_twice 2 "--tessellations 8: named twice" compare --tessellations 8,16,8 --out ${OUT}/compare-bad)
cli_test(compare_variant_twice 2 "--shading/--variant phong: named twice" compare --shading flat,phong,phong --out ${OUT}/compare-bad)
cli_test(compare_no_objects 2 "no_objects.json: no objects to compare" compare ${SCENES}/no_objects.json --out ${OUT}/compare-bad)
cli_test(compare_scene_twice 2 "highlight.json: named highlight as an earlier scene is"
         compare ${CMAKE_SOURCE_DIR}/scenes/highlight.json ${CMAKE_SOURCE_DIR}/scenes/highlight.json --out ${OUT}/compare-bad)
cli_test(compare_bad_detail 2 "--details 2: expected shares of the authored triangles in (0, 1], such as 1/4 or 0.25"
         compare --details 1,2 --out ${OUT}/compare-bad)
cli_test(compare_bad_detail_fraction 2 "--details 1/0: expected shares" compare --details 1/0 --out ${OUT}/compare-bad)
cli_test(compare_detail_twice 2 "--details 0.25: named twice" compare --details 1/4,0.25 --out ${OUT}/compare-bad)
cli_test(compare_bad_metrics 2 "--metrics fpga: expected gpu or cpu" compare --metrics fpga --out ${OUT}/compare-bad)
cli_test(compare_merge_metrics 2 "--merge joins the shards' results as they are" compare --merge ${OUT}/compare-bad --metrics cpu --out ${OUT}/compare-bad)
cli_test(compare_zero_target 2 "--target-error: must be a positive, finite RMSE" compare --target-error 0 --out ${OUT}/compare-bad)
cli_test(compare_unmakeable_out 2 "/proc/no-such: cannot create folder" compare --out /proc/no-such)
# An OBJ framed alone is never seen edge-on or from behind. Each square, 2 x 2, is framed face-on: its
# bounding sphere's radius is sqrt 2, the eye sqrt 2 / sin 22.5 deg * 1.05 = 3.8802 from its centre, so
# its half-side spans 32 / (3.8802 * tan 22.5 deg) = 19.910 pixels of 64, and pixel centres 12.5 to 51.5
# fall inside: 40 x 40. Edge-on or from behind it would cover none.
cli_test(obj_planar_face_on 0 "\"covered_pixels\": 1600" render ${CMAKE_CURRENT_SOURCE_DIR}/data/planar_x.obj --size 64x64 --stats --output ${OUT}/cli-planar-x.png)
cli_test(obj_planar_back_face 0 "\"covered_pixels\": 1600" render ${CMAKE_CURRENT_SOURCE_DIR}/data/planar_back.obj --size 64x64 --stats --output ${OUT}/cli-planar-back.png)
# A picture of the background alone: exit 0, with one warning line and covered_pixels 0.
cli_test(nothing_covered_warns 0 "shadelab: warning: ${SCENES}/looks_away.json: no object covers any pixel of ${OUT}/cli-away.png"
         render ${SCENES}/looks_away.json --size 32x32 --output ${OUT}/cli-away.png)
cli_test(nothing_covered_stats 0 "\"covered_pixels\": 0" render ${SCENES}/looks_away.json --size 32x32 --stats --output ${OUT}/cli-away-stats.png)
# Real models as a user loads them: every OBJ of Debian's assimp-testmodels, and glmark2-data's bunny,
# renders with covered pixels or is refused with exit 2 in one line naming it (skipped without the package).
add_test(NAME cli.obj_corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/obj_corpus.sh $<TARGET_FILE:shadelab> ${OUT}/obj-corpus)
set_tests_properties(cli.obj_corpus PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli SKIP_RETURN_CODE 77)
cli_test(render_auto_tessellation 0 "\"triangles\": 1558" render ${SCENES}/auto_sphere.json --size 64x64 --stats --output ${OUT}/cli-auto.png)
# shadelab bench: a few frames at small sizes, the table and the JSON keys; never a speed.
add_test(NAME cli.bench_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.sh $<TARGET_FILE:shadelab> ${OUT}/bench-smoke)
set_tests_properties(cli.bench_smoke PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
# tools/bench_chart.py: its fits against series with known slopes and exponents, and the whole script.
add_test(NAME cli.bench_chart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_chart.py ${OUT}/bench-chart)
set_tests_properties(cli.bench_chart PROPERTIES LABELS cli)
# Every group that draws the bunny checks its file before measuring anything.
cli_test(bench_missing_bunny 2 "no_such_bunny.obj: cannot read file (install glmark2-data, or pass --bunny)"
         bench --groups bake-off --bunny ${SCENES}/no_such_bunny.obj --out ${OUT}/bench-bad)
cli_test(bench_unknown_group 2 "--groups teapot: unknown group" bench --groups teapot --out ${OUT}/bench-bad)
cli_test(bench_no_group 2 "--groups: no group given" bench --groups , --out ${OUT}/bench-bad)
cli_test(bench_group_twice 2 "--groups floor: named twice" bench --groups floor,pixels,floor --out ${OUT}/bench-bad)
cli_test(bench_shading_twice 2 "--shading flat: named twice" bench --groups floor --shading flat,phong,flat --out ${OUT}/bench-bad)
# tools/atomic_write.py, which the chart scripts write through: whole or not at all, like util/atomic_file.h.
add_test(NAME cli.atomic_write_py COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_atomic_write.py ${OUT})
set_tests_properties(cli.atomic_write_py PROPERTIES LABELS cli)
# tools/cold_start.py: one run of each, the three medians printed; never a speed.
add_test(NAME cli.cold_start_smoke COMMAND ${CMAKE_SOURCE_DIR}/tools/cold_start.py --runs 1 --warmup 0 $<TARGET_FILE:shadelab> --size 16x16)
set_tests_properties(cli.cold_start_smoke PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli
                     PASS_REGULAR_EXPRESSION "render, spawn to exit +median.*render, spawn to PNG written +median.*vulkaninfo --summary +median")
# README.md and docs/*.md: every relative link names a file that exists and every #anchor a heading,
# and the README's layout names each folder of the top level and of src/, and only those.
add_test(NAME cli.doc_links COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.doc_links PROPERTIES LABELS cli)
# Each command's --help and its page under docs/ agree, both ways: every option --help lists is in the
# page's Options table, and every option the table or the synopsis names is in --help.
add_test(NAME cli.doc_options COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_options.py $<TARGET_FILE:shadelab> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.doc_options PROPERTIES LABELS cli)
# Every #include in src/ and shaders/ runs down the layers (util and shaders; scene, mesh and image; gpu;
# render; shading, compare, bench and view; app) or stays in its own; and the check refuses a gpu header
# that includes one of render.
add_test(NAME cli.include_layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${CMAKE_SOURCE_DIR})
add_test(NAME cli.include_layers_refuses COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${CMAKE_CURRENT_SOURCE_DIR}/data/layers)
set_tests_properties(cli.include_layers cli.include_layers_refuses PROPERTIES LABELS cli)
set_tests_properties(cli.include_layers_refuses PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/gpu/up.h:3: #include \"render/down.h\" runs up the layers, from gpu to render")
# The bash completion that the build made from --help offers each command, each command's options and
# their values.
add_test(NAME cli.bash_completion COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bash_completion.py
         $<TARGET_FILE:shadelab> ${CMAKE_BINARY_DIR}/shadelab.bash ${OUT}/bash-completion)
# `cmake --install` into a temporary prefix: the binary, the chart scripts, the completion and the man page.
if(HELP2MAN)
  set(man_page ON)
else()
  set(man_page OFF)
endif()
add_test(NAME cli.install COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_install.py
         ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_VERSION} ${man_page})
set_tests_properties(cli.bash_completion cli.install PROPERTIES LABELS cli)

# render --probe: the JSON against the PNG and itself, in each variant; a pixel with no object, or
# outside the image, is bad input named by its pixel.
add_test(NAME cli.render_probe COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_probe.py $<TARGET_FILE:shadelab>
         ${CMAKE_SOURCE_DIR}/scenes/highlight.json ${OUT}/render-probe)
set_tests_properties(cli.render_probe PROPERTIES ENVIRONMENT "${SHADELAB_TEST_ENV}" LABELS cli)
cli_test(probe_no_object 2 "no object at 2,2" render --size 64x64 --probe 2,2 --output ${OUT}/cli-probe-none.png)
cli_test(probe_outside 2 "--probe 64,10: outside the 64x64 image" render --size 64x64 --probe 64,10 --output ${OUT}/cli-probe-out.png)
cli_test(probe_malformed 2 "--probe 3x4: expected X,Y" render --size 64x64 --probe 3x4 --output ${OUT}/cli-probe-bad.png)
