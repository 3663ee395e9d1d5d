// The SPIR-V modules compiled from shaders/ at build time and embedded in the binary.
#pragma once
#include <cstdint>
#include <span>
#include <string_view>

namespace shadelab {

// The module named as in CMakeLists.txt ("phong.frag", "phong.frag:WRITE_ID"); empty if there is none.
std::span<const uint32_t> find_spirv(std::string_view name);

} // namespace shadelab
