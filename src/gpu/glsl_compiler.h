// GLSL compiled at run time by the glslang library: user-written variants and shader hot reload.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace shadelab {

struct GlslResult {
    std::vector<uint32_t> spirv;  // empty on failure
    std::string error;            // "NAME:LINE: message", one line per problem; empty on success
    bool ok() const { return !spirv.empty(); }
};

// Compiles `source` (named `name` in messages) for Vulkan 1.2 as `stage` (vertex, fragment or compute).
// #include "x" resolves against each of include_dirs in order, then against the copies of shaders/
// embedded at build time, so an installed binary still finds lighting.glsl. `defines` are NAME or NAME=VALUE.
GlslResult compile_glsl(const std::string& source, const std::string& name, VkShaderStageFlagBits stage,
                        const std::vector<std::filesystem::path>& include_dirs = {},
                        const std::vector<std::string>& defines = {});

// The text of shaders/NAME as it was at build time ("lighting.glsl"); empty if there is no such file.
std::string_view embedded_glsl(std::string_view name);

} // namespace shadelab
