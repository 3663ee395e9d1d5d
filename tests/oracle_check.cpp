// Shared by the readback and stability tests: render with primitive IDs, and check every pixel
// against the CPU oracle.
#include "oracle_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scene/scene_json.h"
#include "shading/oracle.h"

namespace shadelab::test {


Scene scene_from(const std::string& json) {
    return parse_scene(json, "test.json", test::data_dir());
}

Readback render(const PreparedScene& scene, const RenderOptions& options) {
    Renderer r = create_renderer(test::gpu(), scene, options);
    render_frames(r, 1);
    Readback out = read_back(r);
    destroy_renderer(r);
    return out;
}

RenderOptions options_for(Shading shading) {
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.shading = shading;
    return options;
}

Readback render(const PreparedScene& scene, Shading shading, uint32_t terms, int w, int h, VkFormat color_format) {
    RenderOptions options = options_for(shading);
    options.width = uint32_t(w);
    options.height = uint32_t(h);
    options.terms = terms;
    options.write_ids = true;
    options.color_format = color_format;
    return render(scene, options);
}

ImageF heat_map(const ImageF& a, const ImageF& b) {
    ImageF out(a.width, a.height, glm::vec4(0, 0, 0, 1));
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        float d = glm::length(glm::vec3(a.pixels[i] - b.pixels[i]));
        out.pixels[i] = glm::vec4(std::min(1.0f, d * 20.0f), std::min(1.0f, d * 2.0f), 0, 1);
    }
    return out;
}

// Renders `scene` with `shading` and compares it with the oracle; returns the number of pixels checked.
size_t expect_matches_oracle(const std::string& name, const PreparedScene& scene, Shading shading, double tolerance,
                             size_t min_covered) {
    Readback gpu = render(scene, shading);
    const Visibility vis = oracle_visibility(scene, kWidth, kHeight, kEdgeMarginPx);
    const ImageF oracle = oracle_image(scene, shading, SHADELAB_TERM_ALL, kWidth, kHeight, gpu.ids);
    const glm::dmat4 vp = view_projection(scene.scene, kWidth, kHeight);
    const glm::vec4 background(glm::vec3(scene.scene.background), 1.0f);

    size_t covered = 0, colour_failures = 0, coverage_failures = 0, on_terminator = 0;
    double worst = 0;
    int worst_x = -1, worst_y = -1;
    std::ostringstream first_coverage;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const size_t i = size_t(y) * kWidth + x;
            const glm::uvec2 id = gpu.ids[i];
            if (id.x == 0) {
                // Background: exactly the clear colour, and no triangle surely covers the centre.
                const bool bad = gpu.color.pixels[i] != background || vis.ids[i].x != 0;
                if (bad && coverage_failures++ == 0) first_coverage << "background at (" << x << "," << y << ")";
                continue;
            }
            ++covered;
            // The triangle the GPU names must contain the centre and be the nearest front face.
            const auto hit = pixel_hit(scene, vp, kWidth, kHeight, x, y, id.x - 1, id.y);
            const bool contains = hit && hit->front &&
                                  std::min({hit->edge_px.x, hit->edge_px.y, hit->edge_px.z}) >= -kEdgeMarginPx;
            const bool nearest = hit && hit->depth <= vis.depth[i] + 1e-5;
            if ((!contains || !nearest || !vis.maybe[i]) && coverage_failures++ == 0)
                first_coverage << "triangle " << id.y << " of object " << id.x - 1 << " at (" << x << "," << y << ")"
                               << (contains ? "" : " does not contain the centre") << (nearest ? "" : " is not the nearest");
            const glm::vec4 d = glm::abs(gpu.color.pixels[i] - oracle.pixels[i]);
            double diff = std::max({d.r, d.g, d.b});
            if (!(diff <= tolerance) && contains) {
                // On a light's terminator: the picture with that light on its other side.
                const glm::vec3 other(oracle_color(scene, shading, SHADELAB_TERM_ALL, vp, kWidth, kHeight, x, y, id.x - 1, id.y, kTerminator));
                const glm::vec3 e = glm::abs(glm::vec3(gpu.color.pixels[i]) - other);
                if (std::max({e.r, e.g, e.b}) <= tolerance) {
                    diff = std::max({e.r, e.g, e.b});
                    ++on_terminator;
                }
            }
            if (!(diff <= tolerance)) ++colour_failures;  // written so that NaN fails
            if (!(diff <= worst)) {
                worst = std::isnan(diff) ? INFINITY : diff;
                worst_x = x;
                worst_y = y;
            }
        }

    if (on_terminator) std::printf("%s: %zu of %zu pixels on a terminator match the oracle with its light on the other side\n", name.c_str(), on_terminator, covered);
    EXPECT_EQ(count_nonfinite(gpu.color), 0) << name << ": NaN or infinity on the render target";
    EXPECT_GE(covered, min_covered) << name << ": the object should be on screen";
    EXPECT_EQ(coverage_failures, 0u) << name << ": coverage disagrees with the CPU rasteriser; first: " << first_coverage.str();
    EXPECT_EQ(colour_failures, 0u) << name << ": " << colour_failures << " of " << covered << " pixels differ by more than " << tolerance * 255.0 << "/255;"
                                   << " largest " << worst * 255.0 << "/255 at (" << worst_x << "," << worst_y << ")";
    if (colour_failures || coverage_failures) {
        const std::string base = test::output_dir() + "/" + name;
        write_png(base + "-rendered.png", gpu.color, Encoding::Linear);
        write_png(base + "-oracle.png", oracle, Encoding::Linear);
        write_png(base + "-diff.png", heat_map(gpu.color, oracle), Encoding::Linear);
        std::fprintf(stderr, "wrote %s-{rendered,oracle,diff}.png\n", base.c_str());
    }
    return covered;
}

} // namespace shadelab::test
