# libFuzzer targets for the two readers of user files. Build with clang:
#   cmake --preset fuzz && cmake --build --preset fuzz
#   build-fuzz/tests/fuzz/fuzz_scene -max_total_time=60 tests/fuzz/corpus/scene
foreach(name scene obj)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE shadelab_input)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
