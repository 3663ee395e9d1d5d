#include "view/reload.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "gpu/glsl_compiler.h"
#include "gpu/pipelines.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::pair<fs::file_time_type, uintmax_t>> snapshot(const fs::path& dir) {
    std::map<std::string, std::pair<fs::file_time_type, uintmax_t>> out;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code e1, e2;
        const auto time = it->last_write_time(e1);
        const auto size = it->file_size(e2);
        if (!e1 && !e2) out[it->path().filename().string()] = {time, size};
    }
    return out;
}

// An editor may be half way through writing the file; the next change brings the rest.
bool read_text(const fs::path& path, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
    return true;
}

// Appends glslang's message lines, leaving out its summary line and lines already there: both stages
// include lighting.glsl, and one mistake there should read once.
void add_lines(std::string& to, const std::string& from) {
    std::istringstream in(from);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line.find("compilation errors") != std::string::npos) continue;
        if (("\n" + to + "\n").find("\n" + line + "\n") != std::string::npos) continue;
        to += (to.empty() ? "" : "\n") + line;
    }
}

} // namespace

ShaderWatch watch_shaders(const fs::path& dir) { return ShaderWatch{dir, snapshot(dir)}; }

bool shaders_changed(ShaderWatch& w) {
    auto now = snapshot(w.dir);
    const bool changed = now != w.stamps;
    w.stamps = std::move(now);
    return changed;
}

VariantSpirv compile_variant(const fs::path& dir, Shading shading) {
    VariantSpirv out;
    const std::string base = variant_shader_base(shading);
    const std::pair<const char*, VkShaderStageFlagBits> stages[] = {{".vert", VK_SHADER_STAGE_VERTEX_BIT},
                                                                    {".frag", VK_SHADER_STAGE_FRAGMENT_BIT}};
    for (const auto& [ext, stage] : stages) {
        const fs::path path = dir / (base + ext);
        std::string text;
        if (!read_text(path, text)) {
            out.error += (out.error.empty() ? "" : "\n") + path.string() + ": cannot read file";
            continue;
        }
        GlslResult r = compile_glsl(text, path.string(), stage, {dir});
        if (!r.ok()) {
            add_lines(out.error, r.error);
            continue;
        }
        (stage == VK_SHADER_STAGE_VERTEX_BIT ? out.vert : out.frag) = std::move(r.spirv);
    }
    if (!out.ok()) out.vert.clear(), out.frag.clear();
    return out;
}

} // namespace shadelab
