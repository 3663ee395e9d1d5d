#include "gpu/glsl_compiler.h"

#include <fstream>
#include <mutex>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

namespace shadelab {

struct EmbeddedText { std::string_view name; std::string_view text; };
extern const EmbeddedText kEmbeddedGlsl[];
extern const int kEmbeddedGlslCount;

std::string_view embedded_glsl(std::string_view name) {
    for (int i = 0; i < kEmbeddedGlslCount; ++i)
        if (kEmbeddedGlsl[i].name == name) return kEmbeddedGlsl[i].text;
    return {};
}

namespace {

// glslang's own DirStackFileIncluder is not installed by Debian: this one looks in the given
// folders, then in the embedded copies of shaders/.
class Includer : public glslang::TShader::Includer {
public:
    explicit Includer(std::vector<std::filesystem::path> dirs) : dirs_(std::move(dirs)) {}

    IncludeResult* includeLocal(const char* header, const char*, size_t) override { return find(header); }
    IncludeResult* includeSystem(const char* header, const char*, size_t) override { return find(header); }
    void releaseInclude(IncludeResult* result) override {
        if (result) {
            delete static_cast<std::string*>(result->userData);
            delete result;
        }
    }

private:
    IncludeResult* find(const char* header) {
        for (const auto& dir : dirs_) {
            std::ifstream in(dir / header, std::ios::binary);
            if (!in) continue;
            std::ostringstream text;
            text << in.rdbuf();
            auto* owned = new std::string(text.str());
            return new IncludeResult((dir / header).string(), owned->data(), owned->size(), owned);
        }
        std::string_view text = embedded_glsl(header);
        if (text.empty()) return nullptr;
        return new IncludeResult(header, text.data(), text.size(), nullptr);
    }

    std::vector<std::filesystem::path> dirs_;
};

// glslang reports "ERROR: name:line: message"; keep "name:line: message" lines only.
std::string tidy_log(const std::string& log) {
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        if (line.rfind("ERROR: ", 0) == 0) line = line.substr(7);
        else continue;
        if (line.find("compilation terminated") != std::string::npos) continue;
        if (line.find("compilation errors") != std::string::npos) continue;  // "1 compilation errors.  No code generated."
        out += (out.empty() ? "" : "\n") + line;
    }
    return out.empty() ? log : out;
}

EShLanguage language(VkShaderStageFlagBits stage) {
    switch (stage) {
    case VK_SHADER_STAGE_VERTEX_BIT: return EShLangVertex;
    case VK_SHADER_STAGE_COMPUTE_BIT: return EShLangCompute;
    default: return EShLangFragment;
    }
}

} // namespace

GlslResult compile_glsl(const std::string& source, const std::string& name, VkShaderStageFlagBits stage,
                        const std::vector<std::filesystem::path>& include_dirs, const std::vector<std::string>& defines) {
    static std::once_flag init;
    std::call_once(init, [] { glslang::InitializeProcess(); });

    std::string preamble;
    for (const std::string& d : defines) {
        const size_t eq = d.find('=');
        preamble += "#define " + (eq == std::string::npos ? d : d.substr(0, eq) + " " + d.substr(eq + 1)) + "\n";
    }
    const EShLanguage lang = language(stage);
    glslang::TShader shader(lang);
    const char* text = source.c_str();
    const char* names = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, nullptr, &names, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);

    GlslResult result;
    Includer includer(include_dirs);
    const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 450, false, messages, includer)) {
        result.error = tidy_log(shader.getInfoLog());
        return result;
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        result.error = name + ": link failed: " + tidy_log(program.getInfoLog());
        return result;
    }
    glslang::SpvOptions options;
    options.validate = true;
    glslang::GlslangToSpv(*program.getIntermediate(lang), result.spirv, &options);
    if (result.spirv.empty()) result.error = name + ": SPIR-V generation failed";
    return result;
}

} // namespace shadelab
