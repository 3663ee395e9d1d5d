// Where inputs and methods fail: numerical edge cases drawn without NaN and checked against the
// oracle, the expected failures of each method stated as figures, and determinism.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "gpu/glsl_compiler.h"
#include "oracle_check.h"
#include "scene/scene_json.h"
#include "shading/lighting.h"
#include "shading/oracle.h"

namespace shadelab {
namespace {

using test::GpuTest;
using test::expect_matches_oracle;
using test::scene_from;

using test::kAllShadings;

struct EdgeCase {
    const char* name;
    const char* json;
    size_t min_covered = test::kWidth * test::kHeight / 50;
};

// Each is drawn in all four variants: no NaN, coverage and colour within 2/255 of the oracle.
const EdgeCase kEdgeCases[] = {
    {"degenerate_triangles", R"({"camera": {"eye": [1.5, 2, 3]}, "objects": [{"mesh": {"file": "degenerate.obj"}}]})"},
    {"two_sided_sheet", R"({"camera": {"eye": [0.5, 0.5, 3]}, "objects": [{"mesh": {"file": "two_sided_sheet.obj"}}]})"},
    {"renormalised_normals", R"({"camera": {"eye": [0, 0, 3]}, "lights": [{"position": [0.3, 0.2, 1.5]}],
        "objects": [{"mesh": {"file": "divergent_normals.obj"}, "material": {"shininess": 30}}]})"},
    {"shininess_1", R"({"objects": [{"material": {"shininess": 1}}]})"},
    // pow(negative, 0.5) is NaN: the guard must hold wherever V.R < 0 on the lit side.
    {"shininess_0_5", R"({"objects": [{"material": {"shininess": 0.5}}]})"},
    {"shininess_1000", R"({"objects": [{"material": {"shininess": 1000}}]})"},
    {"shininess_10000", R"({"objects": [{"material": {"shininess": 10000}}]})"},
    {"light_along_normal", R"({"camera": {"eye": [0, 3, 2]}, "lights": [{"type": "directional", "direction": [0, -1, 0]}],
        "objects": [{"mesh": {"primitive": "plane", "subdivisions": 2}}]})"},
    {"light_grazing", R"({"camera": {"eye": [0, 3, 2]}, "lights": [{"type": "directional", "direction": [1, -1e-6, 0]}],
        "objects": [{"mesh": {"primitive": "plane", "subdivisions": 2}}]})"},
    {"light_behind", R"({"camera": {"eye": [0, 3, 2]}, "lights": [{"type": "directional", "direction": [0.3, 1, 0]}],
        "objects": [{"mesh": {"primitive": "plane", "subdivisions": 2}}]})"},
    {"light_inside_object", R"({"lights": [{"position": [0, 0, 0]}]})"},
    // The plane has a vertex exactly at the origin: there L is the zero vector, which GLSL's normalize
    // would turn into NaN (Gouraud lights that vertex, and the NaN would spread over its triangles).
    {"light_at_a_vertex", R"({"camera": {"eye": [0, 3, 2]}, "lights": [{"position": [0, 0, 0]}, {"position": [0.5, 1, 0.5]}],
        "objects": [{"mesh": {"primitive": "plane", "subdivisions": 2}}]})"},
    {"light_at_surface_point", R"({"lights": [{"position": [0, 0, 1]}], "objects": [{"mesh": {"primitive": "sphere", "segments": 16, "rings": 8}}]})"},
    {"scale_1e-3", R"({"camera": {"eye": [0, 0, 0.003], "near": 0.0001, "far": 1}, "lights": [{"position": [0.002, 0.002, 0.002]}],
        "objects": [{"scale": 0.001}]})"},
    {"scale_1e4", R"({"camera": {"eye": [0, 0, 30000], "near": 100, "far": 100000}, "lights": [{"position": [20000, 20000, 20000]}],
        "objects": [{"scale": 10000}]})"},
    {"scale_1000_to_1", R"({"camera": {"eye": [0, 0.5, 6]}, "objects": [{"scale": [1000, 1, 1], "rotate": [0, 0, 10]}]})"},
    {"mirror_x", R"({"camera": {"eye": [1, 1.5, 3]}, "objects": [{"mesh": {"primitive": "torus"}, "scale": [-1, 1, 1], "rotate": [40, 20, 0]}]})"},
    {"mirror_y", R"({"camera": {"eye": [1, 1.5, 3]}, "objects": [{"mesh": {"primitive": "torus"}, "scale": [1, -1, 1], "rotate": [40, 20, 0]}]})"},
    {"mirror_z", R"({"camera": {"eye": [1, 1.5, 3]}, "objects": [{"mesh": {"primitive": "torus"}, "scale": [1, 1, -1], "rotate": [40, 20, 0]}]})"},
    // Back faces are culled, so from inside a closed sphere nothing is drawn: background only.
    {"camera_inside_sphere", R"({"camera": {"eye": [0, 0, 0.2]}})", 0},
};

void PrintTo(const EdgeCase& c, std::ostream* os) { *os << c.name; }

class EdgeCaseTest : public GpuTest, public ::testing::WithParamInterface<std::tuple<EdgeCase, Shading>> {};

TEST_P(EdgeCaseTest, DrawsNoNaNAndMatchesTheOracle) {
    const auto& [c, shading] = GetParam();
    const PreparedScene scene = prepare_scene(scene_from(c.json));
    const size_t covered = expect_matches_oracle(std::string(c.name) + "-" + to_string(shading), scene, shading,
                                                 test::kTolerance, c.min_covered);
    if (c.min_covered == 0) EXPECT_EQ(covered, 0u);
}

INSTANTIATE_TEST_SUITE_P(Stability, EdgeCaseTest, ::testing::Combine(::testing::ValuesIn(kEdgeCases), ::testing::ValuesIn(kAllShadings)),
                         [](const auto& info) {
                             std::string s = std::string(std::get<0>(info.param).name) + "_" + to_string(std::get<1>(info.param));
                             for (char& ch : s)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return s;
                         });

// Lit from behind or from inside: every covered pixel is exactly the ambient term, in every variant;
// no diffuse or specular may leak through N.L <= 0.
TEST_F(GpuTest, NoLightLeaksThroughTheBackOfASurface) {
    for (const char* json : {R"({"camera": {"eye": [0, 3, 2]}, "lights": [{"type": "directional", "direction": [0.3, 1, 0]}],
                                "objects": [{"mesh": {"primitive": "plane", "subdivisions": 2}}]})",
                             R"({"lights": [{"position": [0, 0, 0]}]})"}) {
        const PreparedScene scene = prepare_scene(scene_from(json));
        const glm::vec3 ambient(scene.scene.lights[0].ambient * scene.objects[0].material.ambient);
        for (Shading shading : kAllShadings) {
            const Readback img = test::render(scene, shading);
            size_t covered = 0, leaks = 0;
            for (size_t i = 0; i < img.ids.size(); ++i) {
                if (img.ids[i].x == 0) continue;
                ++covered;
                const glm::vec3 d = glm::abs(glm::vec3(img.color.pixels[i]) - ambient);
                if (!(std::max({d.r, d.g, d.b}) <= 1e-6f)) ++leaks;
            }
            EXPECT_GT(covered, 500u);
            EXPECT_EQ(leaks, 0u) << to_string(shading) << ": " << json;
        }
    }
}

// RMSE of the render against the exact sphere: per covered pixel, the ray through its centre hits
// the unit sphere at P, whose normal is P, shaded by the CPU model.
double rmse_against_exact_sphere(const PreparedScene& scene, const Readback& img, int w, int h) {
    const glm::dmat4 inv = glm::inverse(view_projection(scene.scene, w, h));
    const std::vector<ShadeLight> lights = shade_lights(scene.scene.lights);
    const glm::dvec3 eye = scene.scene.camera.eye;
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (img.ids[i].x == 0) continue;
            const double nx = (x + 0.5) / w * 2 - 1, ny = (y + 0.5) / h * 2 - 1;
            const glm::dvec4 far_pt = inv * glm::dvec4(nx, ny, 1, 1);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(far_pt) / far_pt.w - eye);
            const double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.0, disc = b * b - c;
            if (disc < 0) continue;  // a pixel the mesh covers but the sphere does not: silhouette, not shading
            const glm::dvec3 P = eye + (-b - std::sqrt(disc)) * dir;
            const glm::dvec3 I = glm::clamp(illuminate(P, P, eye, lights, scene.objects[0].material, false), 0.0, 1.0);
            const glm::dvec3 d = glm::dvec3(glm::vec3(img.color.pixels[i])) - I;
            sum += glm::dot(d, d) / 3.0;
            ++n;
        }
    return std::sqrt(sum / double(n));
}

// The slope of log(error) against log(segments): -1 is first order (error ~ edge length), -2 second.
double convergence_order(Shading shading) {
    std::vector<double> xs, ys;
    for (int segments : {8, 16, 32, 64}) {
        Scene s = scene_from(R"({"lights": [{"position": [2, 2, 2]}], "objects": [{"material": {"shininess": 20}}]})");
        s.objects[0].mesh.segments = segments;
        s.objects[0].mesh.rings = segments / 2;
        const PreparedScene scene = prepare_scene(s);
        const Readback img = test::render(scene, shading, SHADELAB_TERM_ALL, 256, 256);
        xs.push_back(std::log(double(segments)));
        ys.push_back(std::log(rmse_against_exact_sphere(scene, img, 256, 256)));
    }
    const double mx = (xs[0] + xs[1] + xs[2] + xs[3]) / 4, my = (ys[0] + ys[1] + ys[2] + ys[3]) / 4;
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
        sxy += (xs[i] - mx) * (ys[i] - my);
        sxx += (xs[i] - mx) * (xs[i] - mx);
    }
    return sxy / sxx;
}

TEST_F(GpuTest, FlatShadingConvergesOnlyLinearly) {
    const double flat = convergence_order(Shading::Flat);
    const double phong = convergence_order(Shading::Phong);
    RecordProperty("flat_order", std::to_string(flat));
    RecordProperty("phong_order", std::to_string(phong));
    std::printf("convergence order against the exact sphere: flat %.2f, phong %.2f\n", flat, phong);
    // Measured on lavapipe: flat -1.04, phong -1.96. A regression either way moves them.
    EXPECT_NEAR(flat, -1.0, 0.2);
    EXPECT_NEAR(phong, -2.0, 0.3);
}

// A test-only variant with the naive normal transform mat3(M): on a non-uniformly scaled ellipsoid it
// is visibly wrong, while the inverse transpose matches the oracle's analytic normal transform.
TEST_F(GpuTest, NaiveNormalMatrixSkewsTheEllipsoid) {
    std::string source(embedded_glsl("phong.vert"));
    const std::string correct = "mat3(object.normal_matrix)";
    ASSERT_NE(source.find(correct), std::string::npos);
    source.replace(source.find(correct), correct.size(), "mat3(object.model)");
    GlslResult naive = compile_glsl(source, "naive_phong.vert", VK_SHADER_STAGE_VERTEX_BIT);
    ASSERT_TRUE(naive.ok()) << naive.error;

    const PreparedScene scene = prepare_scene(scene_from(R"({"camera": {"eye": [0, 0, 5]},
        "objects": [{"mesh": {"primitive": "sphere", "segments": 64, "rings": 32}, "scale": [2, 1, 0.5], "rotate": [30, 40, 10]}]})"));
    RenderOptions options = test::options_for(Shading::Phong);
    options.write_ids = true;
    options.vert_spirv = naive.spirv;
    Renderer r = create_renderer(test::gpu(), scene, options);
    render_frames(r, 1);
    const Readback img = read_back(r);
    destroy_renderer(r);
    const ImageF oracle = oracle_image(scene, Shading::Phong, SHADELAB_TERM_ALL, test::kWidth, test::kHeight, img.ids);
    double worst = 0, sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < img.ids.size(); ++i) {
        if (img.ids[i].x == 0) continue;
        const glm::vec3 d = glm::abs(glm::vec3(img.color.pixels[i] - oracle.pixels[i]));
        worst = std::max<double>(worst, std::max({d.r, d.g, d.b}));
        sum += glm::dot(d, d) / 3.0;
        ++n;
    }
    const double rmse = std::sqrt(sum / double(n));
    std::printf("naive normal matrix on the ellipsoid: max error %.3f, rmse %.4f\n", worst, rmse);
    // Measured on lavapipe: max 0.870, rmse 0.218; the correct transform passes the 2/255 readback
    // test on the same ellipsoid (OracleTest ellipsoid_phong).
    EXPECT_NEAR(worst, 0.87, 0.1);
    EXPECT_NEAR(rmse, 0.218, 0.04);
}

TEST_F(GpuTest, RenderingIsDeterministic) {
    const PreparedScene scene = prepare_scene(scene_from(R"({"objects": [{"mesh": {"primitive": "torus"}, "rotate": [30, 0, 0]}]})"));
    for (Shading shading : kAllShadings) {
        const Readback first = test::render(scene, shading);
        for (int run = 1; run < 5; ++run) {
            const Readback again = test::render(scene, shading);
            ASSERT_EQ(std::memcmp(first.color.pixels.data(), again.color.pixels.data(), first.color.pixels.size() * sizeof(glm::vec4)), 0)
                << to_string(shading) << ": run " << run << " differs";
        }
    }
}

} // namespace
} // namespace shadelab
