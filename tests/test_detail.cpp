// "detail": "auto" on the GPU: the bunny at the level chosen for the view against the bunny as authored.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "gpu_test_env.h"
#include "image/metrics.h"
#include "mesh/obj.h"
#include "render/renderer.h"
#include "scene/scene_json.h"

namespace shadelab {
namespace {

using test::GpuTest;

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

Scene bunny_scene(const std::string& detail) {
    return parse_scene(R"({"camera": {"eye": [0, 0, 4]}, "objects": [{"mesh": {"file": ")" + std::string(kBunny) +
                           R"(", "detail": )" + detail + "}}]}",
                       "bunny.json", "/");
}

Readback draw(const PreparedScene& scene, uint32_t size) {
    RenderOptions options;
    options.width = options.height = size;
    options.write_ids = true;
    Renderer r = create_renderer(test::gpu(), scene, options);
    render_frames(r, 1);
    Readback back = read_back(r);
    destroy_renderer(r);
    return back;
}

Coverage coverage_of(const Readback& back) {
    Coverage c(back.ids.size());
    for (size_t i = 0; i < back.ids.size(); ++i) c[i] = back.ids[i].x != 0;
    return c;
}

// Covered pixels with an uncovered neighbour (of four): the silhouette's length in pixels.
int64_t silhouette(const Coverage& c, int size) {
    int64_t n = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!c[size_t(y * size + x)]) continue;
            const auto out = [&](int u, int v) { return u < 0 || v < 0 || u >= size || v >= size || !c[size_t(v * size + u)]; };
            n += out(x - 1, y) || out(x + 1, y) || out(x, y - 1) || out(x, y + 1);
        }
    return n;
}

// The auto level moves the silhouette by about its geometric error, within max_error_px, so the
// pixels covered in one image only are at most the silhouette's length times max_error_px. (The
// estimate is below the largest sampled distance, by up to 2.5x, but the silhouette moves on average by
// far less than its largest displacement.) A level past the bound, the coarsest, breaks it.
TEST_F(GpuTest, AutoDetailKeepsTheSilhouetteWithinItsErrorBound) {
    if (!std::filesystem::exists(kBunny)) GTEST_SKIP() << kBunny << " is missing (Debian's glmark2-data)";
    const uint32_t size = 256;
    const double max_error_px = 0.25;
    PrepareOptions at_size;
    at_size.view_height = int(size);
    const PreparedScene authored = prepare_scene(bunny_scene("1"), at_size);
    const Readback full = draw(authored, size);
    const int64_t edge = silhouette(coverage_of(full), int(size));
    EXPECT_GT(edge, 100);
    const auto mismatch = [&](const std::string& detail) {
        const PreparedScene level = prepare_scene(bunny_scene(detail), at_size);
        const Readback back = draw(level, size);
        const ErrorMetrics e = compare_images(back.color, coverage_of(back), full.color, coverage_of(full));
        std::printf("detail %s at %u: share %g, %zu triangles, %.3f px; %lld of %lld silhouette pixels differ in coverage; RMSE %.4f\n",
                    detail.c_str(), size, level.objects[0].detail.share, level.objects[0].mesh.triangle_count(),
                    level.objects[0].detail.error_px, (long long)e.coverage_mismatch, (long long)edge, e.rmse);
        return std::pair{level.objects[0].detail, e.coverage_mismatch};
    };
    const auto [chosen, differ] = mismatch(R"("auto", "max_error_px": 0.25)");
    EXPECT_LT(chosen.share, 1.0);
    EXPECT_LE(chosen.error_px, max_error_px);
    EXPECT_LE(double(differ), max_error_px * double(edge));
    const auto [coarsest, coarsest_differ] = mismatch(std::to_string(1.0 / 64));
    EXPECT_GT(coarsest.error_px, max_error_px);
    EXPECT_GT(double(coarsest_differ), max_error_px * double(edge));
}

// Without a chain (render) the levels are simplified from the coarsest up until one is within the
// bound; with one (compare, the viewer) the level is chosen from it. Both choose the same level.
TEST_F(GpuTest, AutoDetailIsCoarserForASmallerImage) {
    if (!std::filesystem::exists(kBunny)) GTEST_SKIP() << kBunny << " is missing (Debian's glmark2-data)";
    const Scene scene = bunny_scene(R"("auto")");
    const auto chain = std::make_shared<const LodChain>(build_lod_chain(load_obj(kBunny)));
    std::vector<size_t> triangles;
    for (int height : {64, 2048}) {
        PrepareOptions options;
        options.view_height = height;
        const PreparedScene lazy = prepare_scene(scene, options);
        options.chains = {chain};
        const PreparedScene chosen = prepare_scene(scene, options);
        EXPECT_EQ(chosen.objects[0].lod, chain);
        EXPECT_EQ(lazy.objects[0].detail.share, chosen.objects[0].detail.share) << height;
        EXPECT_EQ(lazy.objects[0].mesh.triangle_count(), chosen.objects[0].mesh.triangle_count()) << height;
        EXPECT_LE(lazy.objects[0].detail.error_px, 0.5);
        triangles.push_back(lazy.objects[0].mesh.triangle_count());
    }
    EXPECT_LE(8 * triangles[0], triangles[1]);
    // With no view there is nothing to choose for: the mesh as authored.
    EXPECT_EQ(prepare_scene(scene).objects[0].mesh.triangle_count(), 69666u);
}

} // namespace
} // namespace shadelab
