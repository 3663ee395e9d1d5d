// The run-time GLSL compiler: it finds the embedded includes, and a broken shader gives file and line;
// and the same compiler in a child process, bounded in memory and time.
#include <chrono>

#include <gtest/gtest.h>

#include "gpu/glsl_child.h"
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

// The bounded compiler runs the shadelab binary (SHADELAB_EXE, set by tests/CMakeLists.txt): this
// test binary is not one.
CompileBound test_bound(size_t mib, double seconds) {
    CompileBound b;
    b.memory_mib = mib;
    b.seconds = seconds;
    b.executable = SHADELAB_EXE;
    return b;
}

TEST(BoundedGlsl, GivesWhatTheCompilerGivesInProcess) {
    const std::string source(embedded_glsl("phong.frag"));
    const GlslResult here = compile_glsl(source, "phong.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}, {"WRITE_ID"});
    const GlslResult there = compile_glsl_bounded(source, "phong.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}, {"WRITE_ID"}, test_bound(1024, 60));
    ASSERT_TRUE(there.ok()) << there.error;
    EXPECT_EQ(there.spirv, here.spirv);
    // Its errors too, and a source with any bytes in it (the request is length-prefixed).
    const char raw[] = "#version 450\nvoid main() {\n  undefined_thing;\n}\n// \0 \xff\n";
    const std::string broken(raw, sizeof raw - 1);
    const GlslResult e = compile_glsl_bounded(broken, "mine.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}, {}, test_bound(1024, 60));
    EXPECT_FALSE(e.ok());
    EXPECT_NE(e.error.find("mine.frag:3:"), std::string::npos) << e.error;
    EXPECT_EQ(e.error, compile_glsl(broken, "mine.frag", VK_SHADER_STAGE_FRAGMENT_BIT).error);
}

// A #define that doubles at each level (2^40 terms), unbounded, took the machine's memory; here it
// is one line within the bound: of memory, or of time where the memory bound is far away.
TEST(BoundedGlsl, AnExponentialDefineIsStoppedAtTheBound) {
    std::string source = "#version 450\nlayout(location = 0) out vec4 color;\n#define B0 (1.0)\n";
    for (int i = 1; i <= 40; ++i) source += "#define B" + std::to_string(i) + " (B" + std::to_string(i - 1) + " + B" + std::to_string(i - 1) + ")\n";
    source += "void main() { color = vec4(B40); }\n";
    const auto start = std::chrono::steady_clock::now();
    const GlslResult memory = compile_glsl_bounded(source, "bomb.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}, {}, test_bound(160, 60));
    EXPECT_FALSE(memory.ok());
    EXPECT_EQ(memory.error, "bomb.frag: shader too large to compile (more than 160 MiB of memory; SHADELAB_GLSL_LIMITS=MIB,SECONDS sets the bound)");
    const GlslResult time = compile_glsl_bounded(source, "bomb.frag", VK_SHADER_STAGE_FRAGMENT_BIT, {}, {}, test_bound(65536, 1));
    EXPECT_EQ(time.error, "bomb.frag: shader too large to compile (more than 1 s; SHADELAB_GLSL_LIMITS=MIB,SECONDS sets the bound)");
    // Both within a minute on a loaded machine (about 3 s here); unbounded, neither ends.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 60.0);
}

} // namespace
} // namespace shadelab
