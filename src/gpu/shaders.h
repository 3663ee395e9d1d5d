// The SPIR-V modules compiled from shaders/ at build time and embedded in the binary.
#pragma once
#include <cstdint>
#include <span>
#include <string_view>

namespace shadelab {

// The module named as in CMakeLists.txt ("phong.frag", "phong.frag:WRITE_ID"); empty if there is none.
std::span<const uint32_t> find_spirv(std::string_view name);

// The module that pipelines are built from: find_spirv's, or, where the environment variable
// SHADELAB_SHADER_DIR names a folder of shaders/' sources, the module compiled at run time from the
// GLSL there (once per process; includes resolve in that folder). The tests load mutated shaders
// this way without a rebuild (tools/mutation_test.py). Throws InputError naming the file where a
// source there cannot be read or compiled. Not for speed: each module costs a glslang compile.
std::span<const uint32_t> builtin_spirv(std::string_view name);

} // namespace shadelab
