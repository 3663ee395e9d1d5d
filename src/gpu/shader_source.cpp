#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>

#include "gpu/glsl_compiler.h"
#include "gpu/shaders.h"
#include "util/error.h"

namespace shadelab {

std::span<const uint32_t> builtin_spirv(std::string_view name) {
    const char* dir = std::getenv("SHADELAB_SHADER_DIR");
    if (!dir || !*dir) return find_spirv(name);
    // Each module once per process: a test binary builds hundreds of pipelines from a dozen modules.
    static std::mutex lock;
    static std::map<std::string, std::vector<uint32_t>, std::less<>> compiled;
    const std::lock_guard<std::mutex> hold(lock);
    if (const auto it = compiled.find(name); it != compiled.end()) return it->second;
    const std::string module(name);
    const size_t colon = module.find(':');
    const std::string file = module.substr(0, colon);
    const std::vector<std::string> defines = colon == std::string::npos ? std::vector<std::string>{} : std::vector<std::string>{module.substr(colon + 1)};
    const std::filesystem::path path = std::filesystem::path(dir) / file;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("SHADELAB_SHADER_DIR: " + path.string() + ": cannot read file");
    std::ostringstream text;
    text << in.rdbuf();
    const VkShaderStageFlagBits stage = file.ends_with(".vert") ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
    GlslResult r = compile_glsl(text.str(), path.string(), stage, {dir}, defines);
    if (!r.ok()) throw InputError("SHADELAB_SHADER_DIR: " + r.error);
    return compiled.emplace(module, std::move(r.spirv)).first->second;
}

} // namespace shadelab
