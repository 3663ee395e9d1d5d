// Readback tests: each scene is rendered on the Vulkan device and every pixel is checked against the
// double-precision CPU oracle: coverage against an independent pixel-centre rasteriser, colour within
// 2/255 on 100% of covered pixels, and the background exactly.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "gpu/resources.h"
#include "gpu/scene_gpu.h"
#include "gpu_test_env.h"
#include "oracle_check.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "shading/oracle.h"

namespace shadelab {
namespace {

using test::GpuTest;

using test::kHeight;
using test::kTolerance;
using test::kWidth;
using test::options_for;
using test::render;
using test::scene_from;
using test::expect_matches_oracle;

using test::kAllShadings;

using test::kOracleScenes;
using test::OracleCase;

class OracleTest : public GpuTest, public ::testing::WithParamInterface<std::tuple<OracleCase, Shading>> {};

TEST_P(OracleTest, EveryPixelMatchesTheOracle) {
    const auto& [c, shading] = GetParam();
    PreparedScene scene = prepare_scene(scene_from(c.json));
    expect_matches_oracle(std::string(c.name) + "-" + to_string(shading), scene, shading);
}

INSTANTIATE_TEST_SUITE_P(Scenes, OracleTest, ::testing::Combine(::testing::ValuesIn(kOracleScenes), ::testing::ValuesIn(kAllShadings)),
                         [](const auto& info) {
                             std::string s = std::string(std::get<0>(info.param).name) + "_" + to_string(std::get<1>(info.param));
                             std::replace(s.begin(), s.end(), '-', '_');
                             return s;
                         });

// The seed's worked example: ambient only, so every covered pixel is la * ma.
class WorkedExample : public GpuTest, public ::testing::WithParamInterface<Shading> {};

TEST_P(WorkedExample, MaterialUnderWhiteAndRedLight) {
    struct { glm::dvec3 light; glm::vec3 expected; uint8_t bytes[3]; } cases[] = {
        {{1, 1, 1}, {0.5f, 0.8f, 0.2f}, {128, 204, 51}},
        {{1, 0, 0}, {0.5f, 0.0f, 0.0f}, {128, 0, 0}},
    };
    // Flat, Phong and Blinn-Phong compute la * ma in the fragment's own float arithmetic: exact.
    // Gouraud interpolates three equal vertex colours, and lavapipe's float interpolation is off by
    // up to 1.6e-6 (measured): below 0.5 that flips the rounding tie 255 * 0.5 = 127.5 to 127.
    const bool interpolated = GetParam() == Shading::Gouraud;
    const float value_slack = interpolated ? 1e-5f : 0.0f;
    const int byte_slack = interpolated ? 1 : 0;
    for (const auto& c : cases) {
        Scene s = default_scene();
        s.lights[0].ambient = c.light;
        s.lights[0].diffuse = glm::dvec3(0);
        s.lights[0].specular = glm::dvec3(0);
        s.objects[0].material.ambient = {0.5, 0.8, 0.2};
        Readback img = render(prepare_scene(s), GetParam());
        std::vector<uint8_t> bytes = encode_rgba8(img.color, Encoding::Linear);
        size_t covered = 0, wrong_value = 0, wrong_byte = 0;
        float worst = 0;
        for (size_t i = 0; i < img.ids.size(); ++i) {
            if (img.ids[i].x == 0) continue;
            ++covered;
            const glm::vec3 d = glm::abs(glm::vec3(img.color.pixels[i]) - c.expected);
            worst = std::max({worst, d.r, d.g, d.b});
            if (!(std::max({d.r, d.g, d.b}) <= value_slack)) ++wrong_value;
            for (int k = 0; k < 3; ++k)
                if (std::abs(int(bytes[4 * i + k]) - int(c.bytes[k])) > byte_slack) ++wrong_byte;
        }
        EXPECT_GT(covered, 1000u);
        EXPECT_EQ(wrong_value, 0u) << "largest difference " << worst << ", light (" << c.light.r << "," << c.light.g << "," << c.light.b << ")";
        EXPECT_EQ(wrong_byte, 0u) << "light (" << c.light.r << "," << c.light.g << "," << c.light.b << ")";
    }
}

INSTANTIATE_TEST_SUITE_P(Variants, WorkedExample, ::testing::ValuesIn(kAllShadings),
                         [](const auto& info) { std::string s = to_string(info.param); std::replace(s.begin(), s.end(), '-', '_'); return s; });

TEST_F(GpuTest, FlatShadingGivesOneColourPerTriangle) {
    PreparedScene scene = prepare_scene(scene_from(R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 12, "rings": 6}}]})"));
    Readback img = render(scene, Shading::Flat);
    std::map<std::pair<uint32_t, uint32_t>, glm::vec4> colour_of;
    size_t triangles_seen = 0, mismatches = 0;
    for (size_t i = 0; i < img.ids.size(); ++i) {
        if (img.ids[i].x == 0) continue;
        auto [it, inserted] = colour_of.try_emplace({img.ids[i].x, img.ids[i].y}, img.color.pixels[i]);
        if (inserted) ++triangles_seen;
        else if (it->second != img.color.pixels[i]) ++mismatches;
    }
    EXPECT_GT(triangles_seen, 30u);
    EXPECT_EQ(mismatches, 0u);
    // and the colours differ between triangles: it is faceted, not uniform
    std::set<std::tuple<float, float, float>> distinct;
    for (const auto& [key, c] : colour_of) distinct.insert({c.r, c.g, c.b});
    EXPECT_GT(distinct.size(), triangles_seen / 3);
}

TEST_F(GpuTest, MirroredObjectShowsOutwardFrontFaces) {
    // A sphere is symmetric under x -> -x, so mirroring it must change nothing visible, and
    // lit points must face the light (a flipped normal would leave the lit side dark).
    PreparedScene plain = prepare_scene(scene_from(R"({})"));
    PreparedScene mirrored = prepare_scene(scene_from(R"({"objects": [{"scale": [-1, 1, 1]}]})"));
    ASSERT_TRUE(mirrored.objects[0].mirrored);
    Readback a = render(plain, Shading::Phong), b = render(mirrored, Shading::Phong);
    double worst = 0;
    size_t covered_a = 0, covered_b = 0;
    for (size_t i = 0; i < a.ids.size(); ++i) {
        covered_a += a.ids[i].x != 0;
        covered_b += b.ids[i].x != 0;
        const glm::vec4 d = glm::abs(a.color.pixels[i] - b.color.pixels[i]);
        worst = std::max<double>(worst, std::max({d.r, d.g, d.b}));
    }
    EXPECT_EQ(covered_a, covered_b);
    EXPECT_LE(worst, kTolerance);
}

// Culling back faces on the CPU (mesh/back_faces.h) changes which triangles reach lavapipe, never what
// it draws: each oracle scene in each variant gives the same bytes and the same triangle per pixel
// with it and without it, and the same fragment shader runs (counted before the depth test, so a
// front face it dropped by mistake would show there even where another covers it), while the vertex
// shader runs for fewer vertices. The same holds for the last of two frames, which render_frames
// culled into the index buffers' other half and recorded while the first one rendered.
TEST_F(GpuTest, CullingOnTheCpuChangesTheWorkNotThePicture) {
    ASSERT_TRUE(test::gpu().has_statistics);
    struct Frame {
        Readback pixels;
        FrameTimes counts;
    };
    auto draw = [](const PreparedScene& scene, Shading s, bool cull, int frames = 1) {
        RenderOptions options = options_for(s);
        options.write_ids = true;
        options.cull_on_cpu = cull;
        Renderer r = create_renderer(test::gpu(), scene, options);
        Frame f;
        f.counts = render_frames(r, frames);
        f.pixels = read_back(r);
        destroy_renderer(r);
        return f;
    };
    uint64_t vertices_on = 0, vertices_off = 0;
    for (const OracleCase& c : kOracleScenes) {
        const PreparedScene scene = prepare_scene(scene_from(c.json));
        for (Shading s : kAllShadings) {
            SCOPED_TRACE(std::string(c.name) + " " + to_string(s));
            const Frame on = draw(scene, s, true), off = draw(scene, s, false), second = draw(scene, s, true, 2);
            EXPECT_EQ(on.pixels.ids, off.pixels.ids);
            EXPECT_EQ(on.pixels.color.pixels, off.pixels.color.pixels);
            EXPECT_EQ(on.counts.fragment_invocations, off.counts.fragment_invocations);
            EXPECT_LE(on.counts.vertex_invocations, off.counts.vertex_invocations);
            EXPECT_EQ(second.pixels.ids, on.pixels.ids);
            EXPECT_EQ(second.pixels.color.pixels, on.pixels.color.pixels);
            EXPECT_EQ(second.counts.fragment_invocations, on.counts.fragment_invocations);
            EXPECT_EQ(second.counts.vertex_invocations, on.counts.vertex_invocations);
            vertices_on += on.counts.vertex_invocations;
            vertices_off += off.counts.vertex_invocations;
        }
    }
    EXPECT_LT(double(vertices_on), 0.8 * double(vertices_off));
}

// A frame draws the half of each index buffer that the last cull wrote and pointed `first` at. With a
// fixed camera both halves hold the same triangles, so the test above cannot tell them apart: here half
// 0 is culled for a camera behind the sphere and half 1 for the scene's own. A draw that read half 0
// (or ignored `first`) would send only the hemisphere that faces away, which lavapipe's own culling
// drops, and the sphere's visible side would be missing.
TEST_F(GpuTest, AFrameDrawsTheHalfItsLastCullWrote) {
    const PreparedScene scene = prepare_scene(default_scene());
    PreparedScene behind = scene;
    Camera& c = behind.scene.camera;
    c.eye = c.target - (c.eye - c.target);
    for (Shading s : kAllShadings) {
        SCOPED_TRACE(to_string(s));
        Renderer r = create_renderer(test::gpu(), scene, options_for(s));
        render_frames(r, 1);
        const Readback expected = read_back(r);
        cull_back_faces(r.gpu, behind, false, 0);
        cull_back_faces(r.gpu, scene, false, 1);
        immediate_submit(*r.ctx, [&](VkCommandBuffer cmd) {
            record_frame(cmd, r.target, r.gpu, r.layout, r.pipeline, glm::vec3(scene.scene.background), nullptr);
        });
        const Readback got = read_back(r);
        destroy_renderer(r);
        EXPECT_EQ(got.color.pixels, expected.color.pixels);
    }
}

// The frames `bench` times carry no queries (render_frames' with_queries off): they draw the same bytes
// as frames with them, and report no GPU times or invocation counts rather than stale ones.
TEST_F(GpuTest, FramesWithoutQueriesDrawTheSamePicture) {
    ASSERT_TRUE(test::gpu().has_statistics);
    const PreparedScene scene = prepare_scene(default_scene());
    for (Shading s : kAllShadings) {
        SCOPED_TRACE(to_string(s));
        Renderer r = create_renderer(test::gpu(), scene, options_for(s));
        const FrameTimes with = render_frames(r, 2, true);
        const Readback a = read_back(r);
        const FrameTimes without = render_frames(r, 2, false);
        const Readback b = read_back(r);
        destroy_renderer(r);
        EXPECT_EQ(with.gpu_ms.size(), 2u);
        EXPECT_GT(with.vertex_invocations, 0u);
        EXPECT_EQ(without.wall_ms.size(), 2u);
        EXPECT_TRUE(without.gpu_ms.empty());
        EXPECT_EQ(without.vertex_invocations, 0u);
        EXPECT_EQ(without.fragment_invocations, 0u);
        EXPECT_EQ(a.color.pixels, b.color.pixels);
    }
}

// Baking the scene into the pipeline (RenderOptions::bake_scene) changes where the shaders read the
// eye, the lights and the material from, never what they compute: each oracle scene, and one with all
// eight lights in different colours, gives the same bytes in each variant baked and read from the buffers.
TEST_F(GpuTest, BakingTheSceneChangesTheCodeNotThePicture) {
    auto draw = [](const PreparedScene& scene, Shading s, bool bake) {
        RenderOptions options = options_for(s);
        options.write_ids = true;
        options.bake_scene = bake;
        return render(scene, options);
    };
    std::vector<std::pair<std::string, PreparedScene>> scenes;
    for (const OracleCase& c : kOracleScenes) scenes.emplace_back(c.name, prepare_scene(scene_from(c.json)));
    std::string lights;
    for (int i = 0; i < SHADELAB_MAX_LIGHTS; ++i) {
        const double a = 0.8 * i;
        lights += std::string(i ? "," : "") + "{\"position\": [" + std::to_string(2 * std::cos(a)) + ", " +
                  std::to_string(1.5 - 0.4 * i) + ", " + std::to_string(2 * std::sin(a) + 1) + "], \"diffuse\": [" +
                  std::to_string(0.05 * i) + ", 0.1, " + std::to_string(0.3 - 0.03 * i) + "], \"specular\": [0.1, " +
                  std::to_string(0.02 * i) + ", 0.1], \"ambient\": [0.01, 0.0, " + std::to_string(0.005 * i) + "]}";
    }
    scenes.emplace_back("eight_lights", prepare_scene(scene_from("{\"lights\": [" + lights + "]}")));
    ASSERT_EQ(scenes.back().second.scene.lights.size(), size_t(SHADELAB_MAX_LIGHTS));
    for (const auto& [name, scene] : scenes) {
        for (Shading s : kAllShadings) {
            SCOPED_TRACE(name + " " + to_string(s));
            const Readback baked = draw(scene, s, true), read = draw(scene, s, false);
            EXPECT_EQ(baked.ids, read.ids);
            EXPECT_EQ(baked.color.pixels, read.color.pixels);
        }
    }
}

// What is baked: the eye and every light always, the material only when every object has the same one,
// each float where shared.h puts its constant ID.
TEST(BakeScene, PutsEachValueAtItsConstantId) {
    auto at = [](const SceneConstants& b, int id) { return b.values[size_t(id - SHADELAB_SPEC_EYE)]; };
    const PreparedScene one = prepare_scene(scene_from(R"({"camera": {"eye": [0.5, 1.5, 4]},
        "lights": [{"position": [1, 2, 3], "diffuse": [0.7, 0.6, 0.5]}, {"type": "directional", "direction": [0, 0, -2],
        "specular": [0.25, 0.5, 0.75]}], "objects": [{"material": {"ambient": [0.1, 0.2, 0.3], "shininess": 40}}]})"));
    const SceneConstants b = bake_scene(one);
    EXPECT_EQ(b.parts, SHADELAB_BAKED_FRAME | SHADELAB_BAKED_MATERIAL);
    EXPECT_EQ(at(b, SHADELAB_SPEC_EYE + 1), 1.5f);
    const int l0 = SHADELAB_SPEC_LIGHTS, l1 = SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE;
    EXPECT_EQ(at(b, l0 + 2), 3.0f);   // position z
    EXPECT_EQ(at(b, l0 + 3), 1.0f);   // w = 1: a point light
    EXPECT_EQ(at(b, l0 + 8), 0.6f);   // ld green
    EXPECT_EQ(at(b, l1 + 2), 2.0f);   // -direction as written (the shader normalises it)
    EXPECT_EQ(at(b, l1 + 3), 0.0f);   // w = 0: directional
    EXPECT_EQ(at(b, l1 + 12), 0.75f); // ls blue
    EXPECT_EQ(at(b, SHADELAB_SPEC_MATERIAL + 2), 0.3f);  // ma blue
    EXPECT_EQ(at(b, SHADELAB_SPEC_MATERIAL + 9), 40.0f); // shininess
    EXPECT_EQ(at(b, SHADELAB_SPEC_LIGHTS + 2 * SHADELAB_SPEC_LIGHT_STRIDE), 0.0f);  // no third light

    const PreparedScene two = prepare_scene(scene_from(R"({"objects": [{"mesh": {"primitive": "sphere"}},
        {"mesh": {"primitive": "cube"}, "material": {"shininess": 5}}]})"));
    EXPECT_EQ(bake_scene(two).parts, SHADELAB_BAKED_FRAME);
}

// And the baked pipeline does read the constants: with the eye, the lights and the material wiped
// from the buffers and the push constants behind its back, it draws the same picture, where one that
// reads them draws another.
TEST_F(GpuTest, ABakedPipelineReadsNoLightingFromTheBuffers) {
    const PreparedScene scene = prepare_scene(scene_from(R"({"camera": {"eye": [0.3, 0.4, 3]}})"));
    for (Shading s : kAllShadings) {
        for (bool bake : {true, false}) {
            SCOPED_TRACE(std::string(to_string(s)) + (bake ? " baked" : " read"));
            RenderOptions options = options_for(s);
            options.bake_scene = bake;
            Renderer r = create_renderer(test::gpu(), scene, options);
            render_frames(r, 1);
            const Readback before = read_back(r);
            FrameData* frame = static_cast<FrameData*>(r.gpu.frame.mapped);
            frame->eye = glm::vec4(0.0f);
            for (LightData& light : frame->lights) light = LightData{};
            for (GpuMesh& m : r.gpu.meshes) m.draw.ambient = m.draw.diffuse = m.draw.specular = glm::vec4(0.0f);
            render_frames(r, 1);
            const Readback after = read_back(r);
            destroy_renderer(r);
            if (bake) EXPECT_EQ(before.color.pixels, after.color.pixels);
            else EXPECT_NE(before.color.pixels, after.color.pixels);
        }
    }
}

// A baked renderer whose light moves builds a new pipeline in update_uniforms: its next frame is the
// one a renderer made for the moved light draws, and not the old one.
TEST_F(GpuTest, BakedRendererFollowsAMovedLight) {
    PreparedScene scene = prepare_scene(scene_from(R"({"lights": [{"position": [2, 2, 2]}]})"));
    RenderOptions options = options_for(Shading::Phong);
    Renderer r = create_renderer(test::gpu(), scene, options);
    render_frames(r, 1);
    const Readback before = read_back(r);
    r.scene.scene.lights[0].position = glm::dvec3(-2, 1, 2);
    update_uniforms(r);
    render_frames(r, 1);
    const Readback after = read_back(r);
    destroy_renderer(r);

    scene.scene.lights[0].position = glm::dvec3(-2, 1, 2);
    const Readback want = render(scene, options);
    EXPECT_NE(before.color.pixels, after.color.pixels);
    EXPECT_EQ(after.color.pixels, want.color.pixels);
}

// A reading renderer (the viewer's) is specialised to how specular_power raises the scene's
// shininesses: by squaring as many bits as the largest has, or by pow where one is not whole. Each
// edit below must rebuild its pipeline in update_uniforms, or it would draw x^2 for n = 2.5 (the
// squaring of uint(n)) and x^(5 & 3) for n = 5 (two bits for three). Each frame after an edit is the
// one a renderer made for that shininess draws, and not the one before.
TEST_F(GpuTest, AnEditedShininessRebuildsHowItIsRaised) {
    PreparedScene scene = prepare_scene(scene_from(R"({"objects": [{"material": {"shininess": 2}}]})"));
    for (Shading s : kAllShadings) {
        SCOPED_TRACE(to_string(s));
        RenderOptions options = options_for(s);
        options.bake_scene = false;
        Renderer r = create_renderer(test::gpu(), scene, options);
        EXPECT_EQ(r.constants.shininess_bits, 2);
        render_frames(r, 1);
        std::vector<glm::vec4> last = read_back(r).color.pixels;
        for (auto [n, bits] : {std::pair{2.5, 0}, std::pair{5.0, 3}}) {
            SCOPED_TRACE(n);
            r.scene.objects[0].material.shininess = n;
            update_uniforms(r);
            EXPECT_EQ(r.constants.shininess_bits, bits);
            render_frames(r, 1);
            const std::vector<glm::vec4> now = read_back(r).color.pixels;
            PreparedScene edited = scene;
            edited.objects[0].material.shininess = n;
            EXPECT_NE(now, last);
            EXPECT_EQ(now, render(edited, options).color.pixels);
            last = now;
        }
        destroy_renderer(r);
    }
}

TEST(ShininessBits, TheLargestWholeShininessOrNoneWhereOneIsNotWhole) {
    auto bits = [](const std::string& objects) {
        return shininess_bits(prepare_scene(scene_from("{\"objects\": [" + objects + "]}")));
    };
    auto n = [](const std::string& v) { return "{\"material\": {\"shininess\": " + v + "}}"; };
    EXPECT_EQ(bits(n("1")), 1);
    EXPECT_EQ(bits(n("50") + "," + n("33")), 6);
    EXPECT_EQ(bits(n("64")), 7);
    EXPECT_EQ(bits(n("1023")), 10);
    EXPECT_EQ(bits(n("1024")), 11);
    EXPECT_EQ(bits(n("1025")), 0);
    EXPECT_EQ(bits(n("0.5")), 0);
    EXPECT_EQ(bits(n("37.5")), 0);
    EXPECT_EQ(bits(n("50") + "," + n("2.5")), 0);
    EXPECT_EQ(bits(""), 0);
}

// The 8-bit target (what `bench` measures by default) holds the float target's picture, converted as
// Vulkan converts float to UNORM: each byte is one of the two integers nearest 255 * clamp(value).
TEST_F(GpuTest, EightBitTargetHoldsTheFloatPictureRounded) {
    // Not 0.3: 76.5 is a tie, which lavapipe rounds down and the spec allows.
    PreparedScene scene = prepare_scene(scene_from(R"({"background": [0.2, 0.35, 0.4]})"));
    for (Shading s : kAllShadings) {
        SCOPED_TRACE(to_string(s));
        const Readback f = render(scene, s);
        const Readback b = render(scene, s, SHADELAB_TERM_ALL, kWidth, kHeight, kColorFormat8);
        ASSERT_EQ(f.ids, b.ids);
        double worst = 0;
        size_t exact = 0;
        for (size_t i = 0; i < f.color.pixels.size(); ++i)
            for (int c = 0; c < 4; ++c) {
                const double want = 255.0 * std::clamp<double>(f.color.pixels[i][c], 0.0, 1.0);
                const double got = 255.0 * double(b.color.pixels[i][c]);
                worst = std::max(worst, std::abs(got - want));
                exact += std::abs(got - std::round(want)) < 1e-3;
            }
        EXPECT_LT(worst, 1.0);
        EXPECT_GT(exact, f.color.pixels.size() * 4 * 99 / 100);  // round to nearest, as the spec recommends
    }
}

// A mapped target (RenderOptions::mapped_target, what render, compare and these tests use) is read
// where the frame was drawn; without it the frame is copied to a readback buffer (the viewer's path,
// and any device that cannot render into a linear image). Both must read the same picture and IDs, in
// float and in 8 bits, at a width whose rows lavapipe pads (67 float texels: 1,072 bytes a row) and one
// whose rows it does not.
TEST_F(GpuTest, AMappedTargetReadsTheSamePictureAsACopy) {
    const PreparedScene scene = prepare_scene(default_scene());
    bool padded = false;
    for (const VkExtent2D size : {VkExtent2D{64, 48}, VkExtent2D{67, 45}})
        for (const VkFormat format : {kColorFormat, kColorFormat8})
            for (Shading s : kAllShadings) {
                SCOPED_TRACE(std::string(to_string(s)) + " " + std::to_string(size.width) + " " + std::to_string(format));
                RenderOptions options = options_for(s);
                options.width = size.width;
                options.height = size.height;
                options.write_ids = true;
                options.color_format = format;
                auto draw = [&](bool mapped, bool& was_mapped) {
                    options.mapped_target = mapped;
                    Renderer r = create_renderer(test::gpu(), scene, options);
                    was_mapped = r.target.mapped();
                    EXPECT_EQ(r.color_readback.buffer == VK_NULL_HANDLE, was_mapped);
                    if (was_mapped) padded = padded || r.target.color.row_pitch != size.width * (format == kColorFormat ? 16u : 4u);
                    render_frames(r, 2);  // the second frame drawn over the first, as a sweep draws
                    Readback out = read_back(r);
                    // What `render` encodes its PNG from: the same pixels, in place or in the copy.
                    if (format == kColorFormat) {
                        const FloatRows rows = color_rows(r);
                        EXPECT_EQ(rows.width, int(size.width));
                        EXPECT_EQ(rows.height, int(size.height));
                        for (int y = 0; y < rows.height; ++y)
                            EXPECT_TRUE(std::equal(rows.row(y), rows.row(y) + rows.width, &out.color.at(0, y))) << "row " << y;
                    } else {
                        EXPECT_THROW(color_rows(r), std::logic_error);
                    }
                    destroy_renderer(r);
                    return out;
                };
                bool mapped = false, copied = true;
                const Readback a = draw(true, mapped);
                const Readback b = draw(false, copied);
                EXPECT_TRUE(mapped) << "lavapipe renders into linear images";
                EXPECT_FALSE(copied);
                EXPECT_EQ(a.color.pixels, b.color.pixels);
                EXPECT_EQ(a.ids, b.ids);
                EXPECT_GT(std::count_if(a.ids.begin(), a.ids.end(), [](glm::uvec2 id) { return id.x != 0; }), 100);
            }
    EXPECT_TRUE(padded) << "no case read rows with padding between them";
}

TEST_F(GpuTest, EmptySceneIsBackgroundOnly) {
    PreparedScene scene = prepare_scene(scene_from(R"({"background": [0.2, 0.3, 0.4], "objects": [], "lights": []})"));
    Readback img = render(scene, Shading::Phong);
    for (size_t i = 0; i < img.ids.size(); ++i) {
        ASSERT_EQ(img.ids[i].x, 0u);
        ASSERT_EQ(img.color.pixels[i], glm::vec4(0.2f, 0.3f, 0.4f, 1.0f));
    }
}

// covered_pixels reads the depth image; the ID attachment, checked against the oracle's rasteriser by
// the tests above, says independently which pixels an object was drawn into.
TEST_F(GpuTest, CoveredPixelsAreThePixelsWithAnObjectId) {
    const struct { const char* json; bool empty; } scenes[] = {
        {R"({})", false},
        {R"({"camera": {"eye": [0, 2.5, 3.5]}, "objects": [{"mesh": {"primitive": "plane"}, "scale": 2, "translate": [0, -1, 0]},
            {"mesh": {"primitive": "sphere"}, "scale": 0.6}]})", false},
        {R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 6]}})", true},  // looks away
        {R"({"objects": []})", true},
    };
    for (const auto& [json, empty] : scenes) {
        RenderOptions options = options_for(Shading::Phong);
        options.write_ids = true;
        Renderer r = create_renderer(test::gpu(), prepare_scene(scene_from(json)), options);
        render_frames(r, 2);
        const Readback img = read_back(r);
        const uint64_t covered = covered_pixels(r);
        destroy_renderer(r);
        const auto with_id = uint64_t(std::count_if(img.ids.begin(), img.ids.end(), [](glm::uvec2 id) { return id.x != 0; }));
        EXPECT_EQ(covered, with_id) << json;
        EXPECT_EQ(covered == 0, empty) << json;
    }
}

TEST_F(GpuTest, NoLightsGivesBlack) {
    PreparedScene scene = prepare_scene(scene_from(R"({"lights": []})"));
    Readback img = render(scene, Shading::Gouraud);
    size_t covered = 0;
    for (size_t i = 0; i < img.ids.size(); ++i) {
        if (img.ids[i].x == 0) continue;
        ++covered;
        ASSERT_EQ(img.color.pixels[i], glm::vec4(0, 0, 0, 1));
    }
    EXPECT_GT(covered, 1000u);
}

} // namespace
} // namespace shadelab
