# libFuzzer targets: the two readers of user files, and a scene through to its prepared meshes. Build
# with clang:
#   cmake --preset fuzz && cmake --build --preset fuzz
#   build-fuzz/tests/fuzz/fuzz_scene -max_total_time=60 tests/fuzz/corpus/scene
# The fuzz preset compiles every library they link with -fsanitize=fuzzer-no-link (CMakePresets.json),
# so that libFuzzer sees the readers' and the mesh code's coverage, not the harness's alone;
# tools/test-all.sh checks each target's counters against a floor (tests/fuzz/counter_floors).
foreach(name scene obj prepare)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE shadelab_input)
target_link_libraries(fuzz_obj PRIVATE shadelab_input)
target_link_libraries(fuzz_prepare PRIVATE shadelab_prepare)
