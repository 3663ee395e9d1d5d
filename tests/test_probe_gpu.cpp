// The lighting probe on the GPU (render/gpu_probe.h, shading/probe_report.h): at known pixels of the
// oracle's scenes, in every variant, what the shaders recorded is set against the oracle, against
// itself (its terms add up to what it wrote) and against the picture.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "oracle_check.h"
#include "render/gpu_probe.h"
#include "scene/scene_json.h"
#include "shading/oracle.h"
#include "shading/probe_report.h"

namespace shadelab {
namespace {

// Vectors, points and cosines: the shader's float arithmetic on values of about 1 (a relative error
// of about 1e-6 per operation over a few dozen operations) against the oracle's double.
constexpr double kVectorTolerance = 1e-4;
// A term and a power: x^n with n up to 100 multiplies x's error by n.
constexpr double kTermTolerance = 1e-3;
// The shader's own sum of its terms, re-added in double: float rounding alone.
constexpr double kSumTolerance = 1e-5;
// Gouraud's interpolation against the oracle's weights: lavapipe snaps vertices to 1/256 pixel, which
// moves a weight by about 1/256 over a triangle some 10 pixels across, times colours of about 1.
constexpr double kInterpolationTolerance = 1e-3;

void expect_near3(const glm::dvec3& got, const glm::dvec3& want, double eps, const std::string& what) {
    EXPECT_NEAR(got.x, want.x, eps) << what;
    EXPECT_NEAR(got.y, want.y, eps) << what;
    EXPECT_NEAR(got.z, want.z, eps) << what;
}

struct Case {
    const char* name;
    std::string json;  // empty: the default scene
};

const Case kScenes[] = {
    {"default", ""},
    // scenes/highlight.json: a coarse sphere whose highlight falls inside a triangle.
    {"highlight", R"({"lights": [{"position": [1.89, 1.96, 2.78]}],
        "objects": [{"mesh": {"primitive": "sphere", "segments": 12, "rings": 6}, "material": {"shininess": 100}}]})"},
    // scenes/two_lights.json, coarser, with a rotated and scaled object: a point and a directional light.
    {"two_lights", R"({"lights": [
        {"type": "point", "position": [2, 2, 2], "ambient": [0.05, 0.05, 0.05], "diffuse": [1, 0.9, 0.8], "specular": [1, 1, 1]},
        {"type": "directional", "direction": [1, 0.3, -1], "ambient": [0, 0, 0], "diffuse": [0.2, 0.3, 0.7], "specular": [0.3, 0.3, 0.6]}],
        "objects": [{"mesh": {"primitive": "sphere", "segments": 16, "rings": 8}, "rotate": [20, 30, 0], "scale": [1.2, 0.9, 1],
                     "material": {"ambient": [0.8, 0.8, 0.8], "diffuse": [0.8, 0.8, 0.8], "specular": [1, 1, 1], "shininess": 60}}]})"},
};

class ProbeGpu : public test::GpuTest, public ::testing::WithParamInterface<Shading> {};
class ProbeGpuTest : public test::GpuTest {};

// Pixels across the middle row and column that the oracle's rasteriser says a triangle surely covers.
std::vector<glm::ivec2> covered_pixels(const Visibility& vis, int w, int h) {
    std::vector<glm::ivec2> out;
    for (int k = 1; k < 8; ++k) {
        for (glm::ivec2 p : {glm::ivec2(w * k / 8, h / 2), glm::ivec2(w / 2, h * k / 8)})
            if (vis.ids[size_t(p.y) * w + p.x].x != 0) out.push_back(p);
    }
    return out;
}

TEST_P(ProbeGpu, RecordsWhatTheOracleEvaluates) {
    const Shading shading = GetParam();
    const int w = test::kWidth, h = test::kHeight;
    for (const Case& c : kScenes) {
        SCOPED_TRACE(c.name);
        const PreparedScene scene = prepare_scene(c.json.empty() ? default_scene() : test::scene_from(c.json));
        const Visibility vis = oracle_visibility(scene, w, h, 0.05);
        const std::vector<glm::ivec2> pixels = covered_pixels(vis, w, h);
        ASSERT_GE(pixels.size(), 6u);
        RenderOptions options = test::options_for(shading);
        options.probe = true;
        Renderer r = create_renderer(test::gpu(), scene, options);
        for (const glm::ivec2 px : pixels) {
            const std::string at = std::string(c.name) + " at " + std::to_string(px.x) + "," + std::to_string(px.y);
            set_probe_pixel(r, px.x, px.y);
            render_frames(r, 1);
            const std::optional<ProbeReport> rep = probe_report(r);
            ASSERT_TRUE(rep) << at;
            const GpuProbe& g = rep->gpu;
            const PixelProbe& o = rep->oracle;
            // The triangle the oracle's own rasteriser finds there.
            const glm::uvec2 id = vis.ids[size_t(px.y) * w + px.x];
            EXPECT_EQ(g.object, id.x - 1) << at;
            EXPECT_EQ(g.triangle, id.y) << at;
            // The value the GPU wrote is the pixel in the picture.
            const glm::vec4 pixel = read_back(r).color.at(px.x, px.y);
            EXPECT_EQ(float(g.value.x), pixel.r) << at;
            EXPECT_EQ(float(g.value.y), pixel.g) << at;
            EXPECT_EQ(float(g.value.z), pixel.b) << at;
            expect_near3(g.value, o.value, test::kTolerance, at + ": value against the oracle");

            if (shading == Shading::Gouraud) {
                // Its colour is its three corners' interpolated: clamp(sum w_i c_i), each c_i the oracle's.
                ASSERT_EQ(o.evaluations.size(), 3u);
                glm::dvec3 sum(0.0);
                for (int i = 0; i < 3; ++i) {
                    expect_near3(g.vertex_colors[size_t(i)], o.evaluations[size_t(i)].sum, kTermTolerance, at + ": vertex colour");
                    sum += o.bary[i] * g.vertex_colors[size_t(i)];
                }
                expect_near3(glm::clamp(sum, 0.0, 1.0), g.value, kInterpolationTolerance, at + ": clamp(sum w_i c_i)");
                const glm::dvec3 P = o.bary.x * o.corners[0] + o.bary.y * o.corners[1] + o.bary.z * o.corners[2];
                expect_near3(g.position, P, kVectorTolerance, at + ": position");
                EXPECT_TRUE(g.lights.empty()) << at;
                continue;
            }
            const Evaluation& e = o.evaluations.at(0);
            expect_near3(g.position, e.P, kVectorTolerance, at + ": position");
            expect_near3(gpu_unit_normal(g), e.N, kVectorTolerance, at + ": unit normal");
            EXPECT_NEAR(g.normal_length, glm::length(g.normal), kSumTolerance) << at;
            expect_near3(gpu_unit_view(g), e.V, kVectorTolerance, at + ": view vector");
            ASSERT_EQ(g.lights.size(), scene.scene.lights.size()) << at;
            glm::dvec3 terms(0.0);
            for (size_t i = 0; i < g.lights.size(); ++i) {
                const GpuProbeLight& l = g.lights[i];
                const TermsOfLight& t = e.lights[i];
                expect_near3(gpu_unit_light(l), t.L, kVectorTolerance, at + ": L");
                EXPECT_NEAR(l.NdotL, t.NdotL, kVectorTolerance) << at;
                EXPECT_NEAR(l.base, shading == Shading::BlinnPhong ? t.NdotH : t.VdotR, kVectorTolerance) << at;
                EXPECT_NEAR(l.power, t.power, kTermTolerance) << at;
                expect_near3(l.ambient, t.ambient, kTermTolerance, at + ": ambient");
                expect_near3(l.diffuse, t.diffuse, kTermTolerance, at + ": diffuse");
                expect_near3(l.specular, t.specular, kTermTolerance, at + ": specular");
                terms += l.ambient + l.diffuse + l.specular;
            }
            // Its terms add up to what it wrote, clamped.
            expect_near3(glm::clamp(terms, 0.0, 1.0), g.value, kSumTolerance, at + ": clamp(terms) against the value");
            if (shading == Shading::Flat) {
                // One face, lit at its centroid: the mean of that triangle's corners in the mesh.
                const PreparedObject& obj = r.scene.objects[g.object];
                glm::dvec3 mean(0.0);
                for (int k = 0; k < 3; ++k) {
                    const glm::vec3 p = obj.mesh.positions[obj.mesh.indices[3 * size_t(g.triangle) + size_t(k)]];
                    mean += glm::dvec3(obj.model * glm::dvec4(glm::dvec3(p), 1.0)) / 3.0;
                }
                expect_near3(g.position, mean, kVectorTolerance, at + ": centroid");
            } else {
                // The interpolated normal, shorter than unit, as the shader has it.
                expect_near3(g.normal, o.interpolated_normal, kVectorTolerance, at + ": interpolated normal");
                EXPECT_LE(g.normal_length, 1.0 + kVectorTolerance) << at;
            }
        }
        destroy_renderer(r);
    }
}

INSTANTIATE_TEST_SUITE_P(Variants, ProbeGpu, ::testing::ValuesIn(test::kAllShadings));

// A pixel of background is no object: nothing is recorded there.
TEST_F(ProbeGpuTest, ProbeOnTheBackgroundRecordsNothing) {
    const PreparedScene scene = prepare_scene(default_scene());
    for (Shading s : test::kAllShadings) {
        RenderOptions options = test::options_for(s);
        options.probe = true;
        Renderer r = create_renderer(test::gpu(), scene, options);
        set_probe_pixel(r, 1, 1);
        render_frames(r, 1);
        EXPECT_FALSE(read_probe(r).has_value()) << to_string(s);
        destroy_renderer(r);
    }
}

// The probe's shaders draw the same picture as the variant's own, to the bit.
TEST_F(ProbeGpuTest, ProbeLeavesThePictureAsItIs) {
    const PreparedScene scene = prepare_scene(default_scene());
    for (Shading s : test::kAllShadings) {
        RenderOptions options = test::options_for(s);
        const ImageF plain = test::render(scene, options).color;
        options.probe = true;
        Renderer r = create_renderer(test::gpu(), scene, options);
        set_probe_pixel(r, test::kWidth / 2, test::kHeight / 2);
        render_frames(r, 1);
        const ImageF probed = read_back(r).color;
        destroy_renderer(r);
        ASSERT_EQ(plain.pixels.size(), probed.pixels.size());
        size_t differ = 0;
        for (size_t i = 0; i < plain.pixels.size(); ++i) differ += plain.pixels[i] != probed.pixels[i];
        EXPECT_EQ(differ, 0u) << to_string(s);
    }
}

} // namespace
} // namespace shadelab
