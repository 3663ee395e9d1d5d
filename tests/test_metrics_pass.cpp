// The metrics pass (gpu/metrics_pass.h) against the CPU's metrics (image/metrics.h), its oracle: on
// pictures made by hand to sit on every edge the pass has (the 2/255 and 8/255 lines, NaN and Inf,
// overflowing and subnormal differences, the half-peak cut, coverage in one image only), and on every
// oracle scene as rendered. Counts and the histogram equal exactly, sums to 1e-6, p99 in the same bin,
// the highlight within 1e-6 and 0.01 px, and the heat map within one step of 255.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "view/heatmap.h"
#include "gpu/metrics_pass.h"
#include "gpu_test_env.h"
#include "oracle_check.h"
#include "shared.h"

namespace shadelab {
namespace {

using test::GpuTest;

// A frame made by hand, as record_frame leaves one that is not mapped: colour and IDs in
// TRANSFER_SRC_OPTIMAL, storage images for the pass.
RenderTarget upload_frame(const ImageF& color, const Coverage& coverage) {
    const Context& ctx = test::gpu();
    const VkExtent2D extent{uint32_t(color.width), uint32_t(color.height)};
    std::vector<glm::uvec2> ids(coverage.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = {coverage[i] ? 1u : 0u, 0u};
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    RenderTarget t;
    t.extent = extent;
    t.color = create_image(ctx, extent, kColorFormat, usage, VK_IMAGE_ASPECT_COLOR_BIT);
    t.ids = create_image(ctx, extent, kIdFormat, usage, VK_IMAGE_ASPECT_COLOR_BIT);
    Buffer colors = create_buffer_with(ctx, color.pixels.data(), color.pixels.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    Buffer id_bytes = create_buffer_with(ctx, ids.data(), ids.size() * sizeof(glm::uvec2), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    immediate_submit(ctx, [&](VkCommandBuffer cmd) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {extent.width, extent.height, 1};
        for (auto [image, buffer] : {std::pair{t.color.image, colors.buffer}, std::pair{t.ids.image, id_bytes.buffer}}) {
            transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            vkCmdCopyBufferToImage(cmd, buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
            transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                             VK_ACCESS_2_MEMORY_READ_BIT);
        }
    });
    destroy_buffer(ctx, colors);
    destroy_buffer(ctx, id_bytes);
    return t;
}

Coverage coverage_of(const Readback& r) {
    Coverage c(r.ids.size());
    for (size_t i = 0; i < c.size(); ++i) c[i] = r.ids[i].x != 0;
    return c;
}

// The GPU's figures against the CPU's, for one picture against its reference and one specular picture.
void expect_matches_cpu(const MetricsPass& pass, const MetricsResults& gpu, const ImageF& image, const Coverage& image_cov,
                        const ImageF& reference, const Coverage& reference_cov, const ImageF& specular, double full_scale,
                        const std::string& name) {
    SCOPED_TRACE(name);
    const ErrorMetrics cpu = compare_images(image, image_cov, reference, reference_cov);
    const ErrorMetrics& g = gpu.error;
    EXPECT_EQ(g.compared, cpu.compared);
    EXPECT_EQ(g.coverage_mismatch, cpu.coverage_mismatch);
    EXPECT_EQ(g.nonfinite, cpu.nonfinite);
    EXPECT_EQ(g.over_2_pixels, cpu.over_2_pixels);
    EXPECT_EQ(g.over_8_pixels, cpu.over_8_pixels);
    EXPECT_EQ(read_error_histogram(pass), error_histogram(image, image_cov, reference, reference_cov));
    EXPECT_EQ(g.max_err, cpu.max_err);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(g.sum_sq[c], cpu.sum_sq[c], 1e-6 * cpu.sum_sq[c]) << "channel " << c;
    EXPECT_NEAR(g.rmse, cpu.rmse, 1e-6 * cpu.rmse);
    const BinRange bin = error_bin_range(error_bin(float(g.p99_err)));
    EXPECT_TRUE(cpu.p99_err == g.p99_err || (bin.low <= cpu.p99_err && cpu.p99_err < bin.high))
        << "p99 " << cpu.p99_err << " outside the GPU's bin [" << bin.low << ", " << bin.high << ")";

    const Highlight h = find_highlight(specular, image_cov);
    EXPECT_NEAR(gpu.highlight.peak, h.peak, 1e-6);
    EXPECT_EQ(gpu.highlight.pixels, h.pixels);
    EXPECT_LT(glm::length(gpu.highlight.centroid - h.centroid), 0.01);

    // The device rounds to 8 bits itself; at a tie it may go the other way.
    const std::vector<uint8_t> expected = encode_rgba8(heat_map(image, image_cov, reference, reference_cov, full_scale), Encoding::Linear);
    const std::vector<uint8_t> heat = read_heat_map(pass);
    ASSERT_EQ(heat.size(), expected.size());
    size_t off = 0;
    for (size_t i = 0; i < heat.size(); ++i) off += std::abs(int(heat[i]) - int(expected[i])) > 1;
    EXPECT_EQ(off, 0u) << "heat map bytes more than 1 from the CPU's";
}

// Pictures on every edge the pass has: each pixel drawn from a list of cases, in a fixed sequence.
struct Synthetic {
    ImageF image, reference, specular;
    Coverage image_cov, reference_cov;
};

Synthetic synthetic(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float subnormal = std::numeric_limits<float>::denorm_min() * 1000;
    Synthetic s{ImageF(w, h), ImageF(w, h), ImageF(w, h), Coverage(size_t(w) * h), Coverage(size_t(w) * h)};
    for (size_t i = 0; i < s.image.pixels.size(); ++i) {
        glm::vec4 b(unit(rng), unit(rng), unit(rng), 1), a = b;
        const int c = int(rng() % 3);
        switch (rng() % 21) {
        case 0: break;                                     // exact
        case 1: a[c] += 2.0f / 255.0f; break;              // on the 2/255 line, give or take the rounding
        case 2: a[c] += 8.0f / 255.0f; break;
        case 3: a[c] = kOver2, b[c] = 0; break;            // exactly at the thresholds, and a step either side
        case 4: a[c] = std::nextafter(kOver2, 1.0f), b[c] = 0; break;
        case 5: a[c] = kOver8, b[c] = 0; break;
        case 6: a[c] = std::nextafter(kOver8, 0.0f), b[c] = 0; break;
        case 7: (rng() % 2 ? a : b)[c] = rng() % 3 == 0 ? nan : rng() % 2 ? inf : -inf; break;
        case 8: a[c] = 3e38f, b[c] = -3e38f; break;        // a difference past FLT_MAX
        case 9: a[c] = subnormal, b[c] = 0; break;         // a subnormal difference: 0 on either side
        case 10: a[c] = 1.5f * std::numeric_limits<float>::min(), b[c] = subnormal; break;
        case 11: a[c] = -unit(rng); break;                 // below 0, as a user's variant may write
        case 12: a[c] = 1 + 3 * unit(rng); break;          // errors past 2, the histogram's last bin
        case 13: a[c] += 1e-6f * unit(rng); break;         // below 2^-16, bin 1
        case 14: a[c] = 1.5f * std::numeric_limits<float>::min(), b[c] = std::numeric_limits<float>::min(); break;  // normal inputs, a subnormal difference
        default: a += glm::vec4(noise(rng), noise(rng), noise(rng), 0);
        }
        s.image.pixels[i] = a;
        s.reference.pixels[i] = b;
        const unsigned cov = rng() % 20;
        s.image_cov[i] = cov != 0 && cov != 1;
        s.reference_cov[i] = cov != 0 && cov != 2;
    }
    // A highlight: a blob peaking at 0.9 exactly, pixels exactly on its half and a step below, noise,
    // and NaN, Inf and negative pixels, which are no highlight.
    const glm::vec2 centre(0.6f * w, 0.4f * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float r2 = glm::dot(glm::vec2(x, y) - centre, glm::vec2(x, y) - centre) / (0.02f * w * w);
            float v = std::min(0.89f * std::exp(-r2) + 0.01f * unit(rng), 0.89f);
            const unsigned k = rng() % 50;
            if (k == 0) v = 0.45f;
            if (k == 1) v = std::nextafter(0.45f, 0.0f);
            glm::vec4 p(v * 0.5f, v, v * 0.25f, 1);
            if (k == 2) p.r = nan;
            if (k == 3) p.b = inf;
            if (k == 4) p = glm::vec4(-1);
            s.specular.at(x, y) = p;
        }
    s.specular.at(int(centre.x), int(centre.y)).g = 0.9f;
    s.image_cov[size_t(int(centre.y)) * w + size_t(centre.x)] = 1;
    return s;
}

class MetricsPassTest : public GpuTest {
protected:
    // One pass for the suite's tests, of the size asked for, destroyed before the device is.
    static MetricsPass& pass(VkExtent2D extent) {
        if (pass_.extent.width != extent.width || pass_.extent.height != extent.height) {
            destroy_metrics_pass(test::gpu(), pass_);
            pass_ = create_metrics_pass(test::gpu(), extent);
        }
        return pass_;
    }
    static void TearDownTestSuite() { destroy_metrics_pass(test::gpu(), pass_); }

private:
    static inline MetricsPass pass_;
};

TEST_F(MetricsPassTest, RunsOnTheTestDevice) { EXPECT_TRUE(metrics_pass_supported(test::gpu())); }

TEST_F(MetricsPassTest, PicturesOnEveryEdgeMatchTheCpu) {
    // Odd sizes, so that the last rows are partly covered by the invocations' strides; 173 x 131 is
    // more pixels than invocations, 37 x 23 fewer.
    for (const VkExtent2D e : {VkExtent2D{173, 131}, VkExtent2D{37, 23}})
        for (unsigned seed : {1u, 2u}) {
            const Synthetic s = synthetic(int(e.width), int(e.height), seed);
            RenderTarget image = upload_frame(s.image, s.image_cov), reference = upload_frame(s.reference, s.reference_cov),
                         specular = upload_frame(s.specular, s.image_cov);
            MetricsPass& p = pass(e);
            const MetricsResults gpu = run_metrics(test::gpu(), p, {&image, &reference, &specular, 0.05, true});
            expect_matches_cpu(p, gpu, s.image, s.image_cov, s.reference, s.reference_cov, s.specular, 0.05,
                               std::to_string(e.width) + "x" + std::to_string(e.height) + " seed " + std::to_string(seed));
            EXPECT_GT(gpu.error.nonfinite, 0);
            EXPECT_GT(gpu.highlight.pixels, 0);
            // The same job again: the same bits.
            const MetricSums first = read_metric_sums(p);
            run_metrics(test::gpu(), p, {&image, &reference, &specular, 0.05, true});
            const MetricSums again = read_metric_sums(p);
            EXPECT_EQ(std::memcmp(&first, &again, sizeof(first)), 0);
            for (RenderTarget* t : {&image, &reference, &specular}) destroy_target(test::gpu(), *t);
        }
}

TEST_F(MetricsPassTest, AJobWithoutAReferenceOrASpecularPictureMeasuresNothingOfIt) {
    const Synthetic s = synthetic(40, 30, 3);
    RenderTarget image = upload_frame(s.image, s.image_cov), reference = upload_frame(s.reference, s.reference_cov),
                 specular = upload_frame(s.specular, s.image_cov);
    MetricsPass& p = pass({40, 30});
    run_metrics(test::gpu(), p, {&image, &reference, &specular});
    // The light arc's job: the highlight alone, with nothing left of the job before.
    const MetricsResults arc = run_metrics(test::gpu(), p, {&image, nullptr, &specular});
    EXPECT_EQ(arc.error.compared, 0);
    EXPECT_EQ(arc.error.coverage_mismatch, 0);
    EXPECT_EQ(arc.error.max_err, 0);
    EXPECT_EQ(arc.highlight.pixels, find_highlight(s.specular, s.image_cov).pixels);
    const MetricsResults error = run_metrics(test::gpu(), p, {&image, &reference, nullptr});
    EXPECT_EQ(error.highlight.peak, 0);
    EXPECT_EQ(error.highlight.pixels, 0);
    EXPECT_EQ(error.error.compared, compare_images(s.image, s.image_cov, s.reference, s.reference_cov).compared);
    for (RenderTarget* t : {&image, &reference, &specular}) destroy_target(test::gpu(), *t);
}

// Every oracle scene in flat, Gouraud and Blinn-Phong against Phong, and its specular term alone,
// rendered, measured where the frames lie, then read back and measured on the CPU. Mapped targets and
// copied ones in turn, so that the pass leaves both kinds readable.
TEST_F(MetricsPassTest, EveryOracleSceneMatchesTheCpu) {
    MetricsPass& p = pass({test::kWidth, test::kHeight});
    bool mapped = false;
    for (const test::OracleCase& c : test::kOracleScenes)
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::BlinnPhong}) {
            const PreparedScene scene = prepare_scene(test::scene_from(c.json));
            RenderOptions o = test::options_for(s);
            o.write_ids = true;
            o.metrics_input = true;
            o.mapped_target = mapped = !mapped;
            RenderOptions ref = o, spec = o;
            ref.shading = Shading::Phong;
            spec.terms = SHADELAB_TERM_SPECULAR;
            Renderer a = create_renderer(test::gpu(), scene, o), b = create_renderer(test::gpu(), scene, ref),
                     sp = create_renderer(test::gpu(), scene, spec);
            for (Renderer* r : {&a, &b, &sp}) render_frames(*r, 1);
            const MetricsResults gpu = run_metrics(test::gpu(), p, {&a.target, &b.target, &sp.target, 0.1, true});
            const Readback ra = read_back(a), rb = read_back(b), rs = read_back(sp);
            expect_matches_cpu(p, gpu, ra.color, coverage_of(ra), rb.color, coverage_of(rb), rs.color, 0.1,
                               std::string(c.name) + " " + to_string(s) + (mapped ? " mapped" : " copied"));
            EXPECT_GT(gpu.error.compared, 500) << c.name;
            for (Renderer* r : {&a, &b, &sp}) destroy_renderer(*r);
        }
}

// The viewer's heat map (record_heat_map) against difference_heatmap, its CPU copy: on the edge
// pictures (NaN and Inf weigh 1; errors past the bar's top are white) and on a frame pair as the viewer
// draws them, copied targets, flat against Phong. The largest difference equals exactly; the colours
// within one step of 255, the device's rounding to 8 bits.
TEST_F(MetricsPassTest, TheViewersHeatMapMatchesTheCpu) {
    const auto check = [](MetricsPass& p, const RenderTarget& a, const RenderTarget& b, const ImageF& ca, const ImageF& cb, float range,
                          const std::string& name) -> size_t {
        SCOPED_TRACE(name);
        immediate_submit(test::gpu(), [&](VkCommandBuffer cmd) {
            record_heat_map(test::gpu(), cmd, p, a, b, range);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {p.extent.width, p.extent.height, 1};
            vkCmdCopyImageToBuffer(cmd, p.heat.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, p.heat_readback.buffer, 1, &region);
            transfer_to_host_barrier(cmd);
        });
        float largest = -1;
        const std::vector<uint8_t> expected = encode_rgba8(difference_heatmap(ca, cb, range, largest), Encoding::Linear);
        EXPECT_EQ(read_largest_error(p), largest);
        const std::vector<uint8_t> heat = read_heat_map(p);
        if (heat.size() != expected.size()) {
            ADD_FAILURE() << "heat map of " << heat.size() << " bytes, not " << expected.size();
            return 0;
        }
        size_t off = 0, white = 0;
        for (size_t i = 0; i < heat.size(); ++i) off += std::abs(int(heat[i]) - int(expected[i])) > 1;
        for (size_t i = 0; i < heat.size(); i += 4) white += heat[i] == 255 && heat[i + 1] == 255 && heat[i + 2] == 255;
        EXPECT_EQ(off, 0u) << "heat map bytes more than 1 from the CPU's";
        return white;
    };
    const Synthetic s = synthetic(173, 131, 4);
    RenderTarget image = upload_frame(s.image, s.image_cov), reference = upload_frame(s.reference, s.reference_cov);
    EXPECT_GT(check(pass({173, 131}), image, reference, s.image, s.reference, 0.02f, "edges"), 100u);
    for (RenderTarget* t : {&image, &reference}) destroy_target(test::gpu(), *t);

    const PreparedScene scene = prepare_scene(test::scene_from(R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 12, "rings": 6},
        "material": {"shininess": 100}}]})"));
    RenderOptions o = test::options_for(Shading::Flat);
    o.mapped_target = false;
    o.bake_scene = false;
    o.metrics_input = true;
    RenderOptions ref = o;
    ref.shading = Shading::Phong;
    Renderer a = create_renderer(test::gpu(), scene, o), b = create_renderer(test::gpu(), scene, ref);
    for (Renderer* r : {&a, &b}) render_frames(*r, 1);
    const ImageF ca = read_back(a).color, cb = read_back(b).color;
    check(pass({test::kWidth, test::kHeight}), a.target, b.target, ca, cb, 0.1f, "flat against phong");
    EXPECT_GT(read_largest_error(pass({test::kWidth, test::kHeight})), 0.1f);
    // The pass gave the frames back as it found them: read again, the same pictures.
    EXPECT_EQ(read_back(a).color.pixels, ca.pixels);
    for (Renderer* r : {&a, &b}) destroy_renderer(*r);
}

} // namespace
} // namespace shadelab
