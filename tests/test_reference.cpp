// The analytic reference on the GPU (float32 ray-cast, shaders/reference.frag) against the same
// ray-cast in double precision on the CPU: within 2/255 on every pixel both cover, and silhouettes
// that differ only where a pixel centre grazes the surface.
#include <cstdio>

#include <gtest/gtest.h>

#include "compare/reference.h"
#include "gpu_test_env.h"
#include "image/metrics.h"
#include "scene/scene_json.h"

namespace shadelab {
namespace {

using test::GpuTest;

struct GpuReference {
    ImageF color;
    Coverage coverage;
};

GpuReference render_reference(const PreparedScene& prepared, Shading variant, int w, int h) {
    RenderOptions options;
    options.width = uint32_t(w);
    options.height = uint32_t(h);
    options.write_ids = true;
    Renderer r = create_renderer(test::gpu(), reference_scene(prepared), reference_options(options, variant));
    render_frames(r, 1);
    Readback back = read_back(r);
    destroy_renderer(r);
    GpuReference out{back.color, Coverage(back.ids.size())};
    for (size_t i = 0; i < back.ids.size(); ++i) out.coverage[i] = back.ids[i].x != 0;
    return out;
}

void expect_reference_matches_cpu(const std::string& name, const std::string& json, Shading variant) {
    SCOPED_TRACE(name);
    constexpr int w = 128, h = 96;
    const PreparedScene prepared = prepare_scene(parse_scene(json, name + ".json", test::data_dir()));
    ASSERT_TRUE(has_analytic_form(prepared.scene));
    const GpuReference gpu = render_reference(prepared, variant, w, h);
    const CpuReference cpu = cpu_reference(prepared, variant, SHADELAB_TERM_ALL, w, h);
    const ErrorMetrics m = compare_images(gpu.color, gpu.coverage, cpu.color, cpu.coverage);
    int64_t covered = 0;
    for (uint8_t c : cpu.coverage) covered += c;
    EXPECT_GT(covered, 500) << "the surface should fill a good part of the picture";
    std::printf("%s: %lld covered, max error %.2f/255, %lld coverage mismatches\n", name.c_str(), (long long)covered, m.max_err * 255, (long long)m.coverage_mismatch);
    write_png(test::output_dir() + "/reference-" + name + ".png", gpu.color, Encoding::Linear);
    EXPECT_LE(m.max_err, 2.0 / 255.0) << "worst pixel";
    // Silhouette pixels whose centre grazes the surface may fall either way in float32.
    EXPECT_LE(m.coverage_mismatch, covered / 200 + 4);
    // Where nothing is hit, the background.
    for (size_t i = 0; i < gpu.coverage.size(); ++i)
        if (!gpu.coverage[i]) ASSERT_EQ(gpu.color.pixels[i], glm::vec4(0, 0, 0, 1)) << "pixel " << i;
}

class ReferenceTest : public GpuTest {};

TEST_F(ReferenceTest, Sphere) {
    expect_reference_matches_cpu("sphere", R"({"lights": [{"position": [1.89, 1.96, 2.78]}],
        "objects": [{"mesh": {"primitive": "sphere"}, "material": {"shininess": 100}}]})", Shading::Phong);
}

TEST_F(ReferenceTest, RotatedEllipsoidBlinn) {
    expect_reference_matches_cpu("ellipsoid", R"({"camera": {"eye": [0, 0, 5]}, "lights": [{"position": [3, 3, 4]}],
        "objects": [{"mesh": {"primitive": "sphere"}, "scale": [2, 1, 0.5], "rotate": [20, 30, 0]}]})", Shading::BlinnPhong);
}

TEST_F(ReferenceTest, Torus) {
    expect_reference_matches_cpu("torus", R"({"camera": {"eye": [0, 2, 3]},
        "objects": [{"mesh": {"primitive": "torus"}, "rotate": [10, 0, 20], "material": {"shininess": 30}}]})", Shading::Phong);
}

TEST_F(ReferenceTest, CubeAndPlaneTwoLights) {
    expect_reference_matches_cpu("cube_plane", R"({"camera": {"eye": [2, 2.5, 4]},
        "lights": [{"position": [2, 3, 2]}, {"type": "directional", "direction": [-1, -1, -0.5], "specular": [0.5, 0.5, 0.5]}],
        "objects": [{"mesh": {"primitive": "cube"}, "rotate": [0, 30, 0], "scale": 0.5, "translate": [0, 0.5, 0]},
                    {"mesh": {"primitive": "plane"}, "scale": 2}]})", Shading::Phong);
}

TEST_F(ReferenceTest, MirroredTorus) {
    expect_reference_matches_cpu("mirrored", R"({"camera": {"eye": [0, 2, 3]},
        "objects": [{"mesh": {"primitive": "torus", "major": 0.8, "minor": 0.3}, "scale": [-1, 1, 1.3], "rotate": [30, 0, 0]}]})",
                                 Shading::Phong);
}

} // namespace
} // namespace shadelab
