// The run-time GLSL compiler: it finds the embedded includes, and a broken shader gives file and line.
#include <gtest/gtest.h>

#include "gpu/glsl_compiler.h"
#include "gpu/shaders.h"

namespace shadelab {
namespace {

TEST(Glsl, CompilesTheEmbeddedVariantsLikeTheBuild) {
    for (const char* name : {"phong.frag", "gouraud.vert", "flat.frag"}) {
        std::string source(embedded_glsl(name));
        ASSERT_FALSE(source.empty()) << name;
        const VkShaderStageFlagBits stage = std::string(name).ends_with(".vert") ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
        GlslResult r = compile_glsl(source, name, stage);
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_EQ(r.spirv[0], 0x07230203u);  // the SPIR-V magic number
        EXPECT_FALSE(find_spirv(name).empty());
    }
}

TEST(Glsl, DefinesReachThePreprocessor) {
    GlslResult with = compile_glsl(std::string(embedded_glsl("phong.frag")), "phong.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}, {"WRITE_ID"});
    GlslResult without = compile_glsl(std::string(embedded_glsl("phong.frag")), "phong.frag", VK_SHADER_STAGE_FRAGMENT_BIT);
    ASSERT_TRUE(with.ok() && without.ok());
    EXPECT_NE(with.spirv.size(), without.spirv.size());  // the ID output adds code
}

TEST(Glsl, ErrorsNameTheFileAndLine) {
    const std::string source = "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"lighting.glsl\"\n"
                               "layout(location = 0) out vec4 color;\nvoid main() {\n  color = vec4(undefined_thing);\n}\n";
    GlslResult r = compile_glsl(source, "mine.frag", VK_SHADER_STAGE_FRAGMENT_BIT);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("mine.frag:6:"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("undefined_thing"), std::string::npos) << r.error;
}

TEST(Glsl, MissingIncludeIsAnError) {
    GlslResult r = compile_glsl("#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"nope.glsl\"\nvoid main() {}\n",
                                "x.frag", VK_SHADER_STAGE_FRAGMENT_BIT);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("nope.glsl"), std::string::npos) << r.error;
}

} // namespace
} // namespace shadelab
