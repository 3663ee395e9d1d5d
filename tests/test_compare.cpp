// `shadelab compare` on the GPU: the figures its story rests on, measured and asserted with a margin.
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "compare/results.h"
#include "compare/sweep.h"
#include "gpu/metrics_pass.h"
#include "gpu_test_env.h"
#include "mesh/lod.h"
#include "render/auto_tessellation.h"
#include "util/error.h"
#include "util/files.h"
#include "util/scope.h"

namespace shadelab {
namespace {

using test::GpuTest;

class CompareTest : public GpuTest {
protected:
    static SweepScene builtin(const std::string& name) {
        for (SweepScene& s : builtin_scenes(test::output_dir() + "/compare-scenes"))
            if (s.name == name) return s;
        ADD_FAILURE() << "no built-in scene " << name;
        return {};
    }
    static Variant variant(Shading s) { return {to_string(s), s, {}, {}}; }
    static SweepSettings settings() {
        SweepSettings s;
        s.width = s.height = 128;
        s.timing.min_frames = 1;
        s.timing.max_ms = 20;  // these tests check no time: enough to time, not to settle
        s.pipelines = &test::pipelines();  // as compare's run has one
        return s;
    }
    // Accuracy and speed, as compare measures them.
    static Row run(const SweepScene& scene, Shading shading, const Level& level) {
        const Variant v = variant(shading);
        const Reference ref = make_reference(test::gpu(), scene, v, settings());
        Shot shot;
        Row row = measure(test::gpu(), scene, v, level, ref, settings(), shot);
        time_together(test::gpu(), {{&scene, &v, level, &row}}, settings());
        return row;
    }
};

TEST_F(CompareTest, GouraudLosesTheTightHighlightOnTheCoarsestMeshAndPhongKeepsIt) {
    // Measured at 128x128: Gouraud 0.997 (the highlight is gone), Phong 0.012.
    const SweepScene scene = builtin("highlight");
    const Row gouraud = run(scene, Shading::Gouraud, {8});
    const Row phong = run(scene, Shading::Phong, {8});
    EXPECT_GT(gouraud.peak_err, 0.8);
    EXPECT_LT(phong.peak_err, 0.05);
    EXPECT_EQ(gouraud.reference, "analytic ray-cast");
}

TEST_F(CompareTest, ErrorFallsAsTessellationRisesForEachVariant) {
    for (const char* name : {"highlight", "ellipsoid", "torus"}) {
        const SweepScene scene = builtin(name);
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
            const Reference ref = make_reference(test::gpu(), scene, variant(s), settings());
            double previous = 1e9;
            for (int level : {8, 32, 128}) {
                Shot shot;
                const Variant v = variant(s);
                Row row = measure(test::gpu(), scene, v, {level}, ref, settings(), shot);
                time_together(test::gpu(), {{&scene, &v, {level}, &row}}, settings());
                EXPECT_LT(row.error.rmse, previous) << name << " " << to_string(s) << " at " << level;
                previous = row.error.rmse;
                EXPECT_GT(row.wall_ms, 0);
                EXPECT_GE(row.wall_ms, row.wall_ms_p10);
                EXPECT_GE(row.wall_ms_p90, row.wall_ms);
                EXPECT_GE(row.timed_frames, 1);
                EXPECT_GT(row.fragment_invocations, 0u);
            }
        }
    }
}

TEST_F(CompareTest, PhongOnCreasedCubeMatchesTheAnalyticCube) {
    // The creased cube's face normals are the surface's own: Phong is exact up to float rounding.
    const Row row = run(builtin("cube-creased"), Shading::Phong, {8});
    EXPECT_LT(row.error.max_err, 1.0 / 255.0);
    EXPECT_EQ(row.error.coverage_mismatch, 0);
}

TEST_F(CompareTest, RecommendationMeetsItsTarget) {
    const SweepScene scene = builtin("highlight");
    std::vector<Row> rows;
    for (Shading s : {Shading::Gouraud, Shading::Phong})
        for (int level : {8, 32, 128}) rows.push_back(run(scene, s, {level}));
    const double target = 0.01;
    const auto recs = recommend(rows, target);
    ASSERT_EQ(recs.size(), 1u);
    ASSERT_TRUE(recs[0].row.has_value());
    EXPECT_LE(recs[0].row->error.rmse, target);
    // Within the timing noise of the cheapest row that meets the target, by the cost the
    // recommendation ranks on (wall_ms_p10: results.h), not the median, which may order them otherwise.
    for (const Row& r : rows)
        if (r.error.rmse <= target) EXPECT_LE(recs[0].row->wall_ms_p10, r.wall_ms_p10 * (1 + kTimingNoise));
}

TEST_F(CompareTest, LightArcShowsGouraudPoppingAndPhongSteady) {
    // Measured at 128x128, 30 steps over 120 degrees, tessellation 16: peak CV Gouraud about 2, Phong 0.002.
    const auto series = light_sweep(test::gpu(), builtin("highlight"), {variant(Shading::Gouraud), variant(Shading::Phong)}, {16}, 30,
                                    120.0, settings());
    ASSERT_EQ(series.size(), 3u);  // the Phong reference, Gouraud, Phong
    EXPECT_EQ(series[0].shading, "reference-phong");
    EXPECT_LT(series[0].peak_cv, 0.02);
    EXPECT_GT(series[1].peak_cv, 0.5);
    EXPECT_LT(series[2].peak_cv, 0.02);
    EXPECT_EQ(series[1].peak.size(), 30u);
}

TEST_F(CompareTest, AutoTessellationMeetsItsTargetOnTheBuiltInScenes) {
    // The rule picks L from the variant and the projected size; measured at L, the RMSE against the
    // analytic reference must be within the target, for every variant and two targets.
    for (const char* name : {"highlight", "grazing", "ellipsoid", "torus"}) {
        const SweepScene scene = builtin(name);
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
            const Reference ref = make_reference(test::gpu(), scene, variant(s), settings());
            for (double target : {0.02, 0.01}) {
                const int level = auto_level(scene.scene.objects[0], scene.scene.camera, s, target, 128, 128);
                Shot shot;
                const Row row = measure(test::gpu(), scene, variant(s), {level}, ref, settings(), shot);
                EXPECT_LE(row.error.rmse, target) << name << " " << to_string(s) << " at " << level;
                std::printf("auto %s %s target %.3f: level %d, rmse %.5f\n", name, to_string(s), target, level, row.error.rmse);
            }
        }
    }
}

// What a configuration fails on reaches the user named with the scene, the variant and the level, or
// the reference it was making: the renderer's own message names only the object. The device's
// largest allocation is lowered on a copy of the test context, as in test_device_limits.cpp.
TEST_F(CompareTest, AConfigurationThatFailsIsNamedWithItsSceneVariantAndLevel) {
    auto error_of = [](auto&& work) -> std::string {
        try {
            work();
        } catch (const InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "accepted what the device cannot hold";
        return "";
    };
    SweepSettings small_target = settings();
    small_target.width = 64;
    small_target.height = 48;  // a 48 KiB float target
    Context small = test::gpu();
    // The highlight sphere at level 64 is 64 segments by 32 rings: 3968 triangles, whose indices take
    // 95,232 bytes in the cull's two halves.
    small.max_allocation = 95'231;
    const SweepScene highlight = builtin("highlight");
    const Reference ref = make_reference(test::gpu(), highlight, variant(Shading::Phong), small_target);
    Shot shot;
    const std::string too_big = "built-in scene highlight, phong at tessellation 64: objects[0]: its mesh of 3968 triangles needs 48 KiB of "
                                "vertices and 93 KiB of indices (each triangle's twice, for the cull), each in one allocation, and this "
                                "device allows at most 92 KiB";
    EXPECT_EQ(error_of([&] { measure(small, highlight, variant(Shading::Phong), {64}, ref, small_target, shot); }), too_big);
    const Variant timed = variant(Shading::Phong);
    Row row;
    EXPECT_EQ(error_of([&] { time_together(small, {{&highlight, &timed, {64}, &row}}, small_target); }), too_big);

    // A scene given by its file is named by its path; an analytic reference by its lighting model.
    const std::string path = test::output_dir() + "/compare-scenes/user-limits.json";  // beside builtin()'s
    write_file(path, R"({"objects": [{"mesh": {"primitive": "sphere"}}]})");
    const SweepScene user = load_sweep_scene(path);
    small.max_allocation = 1024;
    EXPECT_EQ(error_of([&] { make_reference(small, user, variant(Shading::BlinnPhong), small_target); }),
              path + ", the analytic blinn-phong reference: --size 64x48: its colour target needs 48 KiB in one allocation, "
                     "and this device allows at most 1 KiB");

    // A mesh from a file is referred to Phong on the mesh as authored: the icosphere's 1280 triangles,
    // whose indices take 30,720 bytes; a 4x4 target is 256.
    SweepSettings tiny = small_target;
    tiny.width = tiny.height = 4;
    small.max_allocation = 30'719;
    EXPECT_EQ(error_of([&] { make_reference(small, builtin("obj-icosphere"), variant(Shading::Gouraud), tiny); }),
              "built-in scene obj-icosphere, the phong reference as authored: objects[0] (icosphere.obj): its mesh "
              "of 1280 triangles needs 16 KiB of vertices and 30 KiB of indices (each triangle's twice, for the cull), each in "
              "one allocation, and this device allows at most 29 KiB");

    // The light arc names the series that failed: a variant at the arc's level, or the reference
    // beside it (analytic here, or the finer mesh's level), not the arc's level for both.
    const std::vector<Variant> phong = {variant(Shading::Phong)};
    small.max_allocation = 95'231;
    EXPECT_EQ(error_of([&] { light_sweep(small, highlight, phong, {64}, 2, 120.0, small_target); }),
              "built-in scene highlight, the light arc, phong at tessellation 64: objects[0]: its mesh of 3968 triangles "
              "needs 48 KiB of vertices and 93 KiB of indices (each triangle's twice, for the cull), each in one "
              "allocation, and this device allows at most 92 KiB");
    small.max_allocation = 1024;
    EXPECT_EQ(error_of([&] { light_sweep(small, highlight, phong, {64}, 2, 120.0, small_target); }),
              "built-in scene highlight, the light arc's analytic phong reference: --size 64x48: its colour target needs "
              "48 KiB in one allocation, and this device allows at most 1 KiB");
    small.max_allocation = 30'719;
    EXPECT_EQ(error_of([&] { light_sweep(small, builtin("obj-icosphere"), phong, {8, 0.0625}, 2, 120.0, tiny); }),
              "built-in scene obj-icosphere, the light arc's phong reference as authored: objects[0] (icosphere.obj): its "
              "mesh of 1280 triangles needs 16 KiB of vertices and 30 KiB of indices (each triangle's twice, for the cull), "
              "each in one allocation, and this device allows at most 29 KiB");
}

// A mesh from a file is swept on its level of detail against the mesh as authored: Phong at detail 1 is
// its own reference (error 0 by construction, the chart's floor), and every variant's error and the
// projected geometric error grow as the detail falls.
TEST_F(CompareTest, MeshFromAFileIsSweptOnItsLevelOfDetailAgainstTheMeshAsAuthored) {
    const SweepScene scene = builtin("obj-icosphere");
    const Row exact = run(scene, Shading::Phong, {8, 1.0});
    EXPECT_EQ(exact.error.rmse, 0.0);
    EXPECT_EQ(exact.error.max_err, 0.0);
    EXPECT_EQ(exact.error.coverage_mismatch, 0);
    EXPECT_EQ(exact.reference, "phong as authored");
    EXPECT_EQ(exact.tessellation, 0);
    EXPECT_EQ(exact.detail, 1.0);
    EXPECT_EQ(exact.triangles, 1280u);
    EXPECT_EQ(exact.geometric_error_px, 0.0);
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
        const Reference ref = make_reference(test::gpu(), scene, variant(s), settings());
        double previous = -1, previous_px = -1;
        for (double detail : {1.0, 0.25, 0.0625}) {
            Shot shot;
            const Row row = measure(test::gpu(), scene, variant(s), {8, detail}, ref, settings(), shot);
            EXPECT_GT(row.error.rmse, previous) << to_string(s) << " at detail " << detail;
            EXPECT_GT(row.geometric_error_px, previous_px) << to_string(s) << " at detail " << detail;
            EXPECT_EQ(row.triangles, size_t(1280 * detail));
            previous = row.error.rmse;
            previous_px = row.geometric_error_px;
        }
    }
}

// The metrics pass against the CPU, its oracle, on compare's default sweep at 128x128 (a quarter of its
// pixels): every built-in scene and variant at every default level (tessellations 8 to 256, meshes from
// files at details 1 to 1/64, where Phong at 1 is its own reference, error 0), and the default light
// arc, 90 steps of every variant at tessellation 16. Counts equal exactly, sums to 1e-6, p99 in the
// same histogram bin, the highlight within 1e-6 and 0.01 px, the saved heat map within one step of 255
// (the device's rounding to 8 bits).
TEST_F(CompareTest, TheMetricsPassMatchesTheCpuOnTheDefaultSweep) {
    const SweepSettings cpu = settings();
    SweepSettings gpu = settings();
    MetricsPass pass = create_metrics_pass(test::gpu(), {gpu.width, gpu.height});
    const AtScopeEnd destroy{[&] { destroy_metrics_pass(test::gpu(), pass); }};
    gpu.metrics = &pass;
    size_t rows = 0;
    for (const SweepScene& scene : builtin_scenes(test::output_dir() + "/compare-scenes")) {
        std::map<Shading, std::pair<Reference, Reference>> references;  // by the reference's model: on the CPU, on the GPU
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
            const Shading model = s == Shading::BlinnPhong ? s : Shading::Phong;
            if (!references.count(model))
                references[model] = {make_reference(test::gpu(), scene, variant(s), cpu), make_reference(test::gpu(), scene, variant(s), gpu)};
            const auto& [ref_cpu, ref_gpu] = references[model];
            EXPECT_NEAR(ref_gpu.shot.highlight.peak, ref_cpu.shot.highlight.peak, 1e-6) << scene.name;
            EXPECT_LT(glm::length(ref_gpu.shot.highlight.centroid - ref_cpu.shot.highlight.centroid), 0.01) << scene.name;
            for (const Level& level : sweep_levels(scene, geometric_levels(8, 256, 6), default_detail_shares())) {
                const std::string name = scene.name + " " + to_string(s) + " " + level_text(scene, level);
                SCOPED_TRACE(name);
                Shot shot_cpu, shot_gpu;
                const Row c = measure(test::gpu(), scene, variant(s), level, ref_cpu, cpu, shot_cpu);
                const Row g = measure(test::gpu(), scene, variant(s), level, ref_gpu, gpu, shot_gpu);
                EXPECT_EQ(g.error.compared, c.error.compared);
                EXPECT_EQ(g.error.coverage_mismatch, c.error.coverage_mismatch);
                EXPECT_EQ(g.error.nonfinite, c.error.nonfinite);
                EXPECT_EQ(g.error.over_2_pixels, c.error.over_2_pixels);
                EXPECT_EQ(g.error.over_8_pixels, c.error.over_8_pixels);
                EXPECT_EQ(g.error.max_err, c.error.max_err);
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.error.sum_sq[k], c.error.sum_sq[k], 1e-6 * c.error.sum_sq[k]);
                EXPECT_NEAR(g.error.rmse, c.error.rmse, 1e-6 * c.error.rmse);
                EXPECT_EQ(error_bin(float(g.error.p99_err)), error_bin(float(c.error.p99_err)))
                    << "p99 " << g.error.p99_err << " against " << c.error.p99_err;
                EXPECT_NEAR(g.peak_err, c.peak_err, 1e-6);
                EXPECT_NEAR(g.centroid_px, c.centroid_px, 0.01);
                EXPECT_NEAR(shot_gpu.highlight.peak, shot_cpu.highlight.peak, 1e-6);
                EXPECT_EQ(shot_gpu.highlight.pixels, shot_cpu.highlight.pixels);
                EXPECT_LT(glm::length(shot_gpu.highlight.centroid - shot_cpu.highlight.centroid), 0.01);
                EXPECT_EQ(shot_gpu.color.pixels, shot_cpu.color.pixels);
                ASSERT_EQ(shot_gpu.heat.size(), shot_cpu.heat.size());
                size_t off = 0;
                for (size_t i = 0; i < shot_gpu.heat.size(); ++i) off += std::abs(int(shot_gpu.heat[i]) - int(shot_cpu.heat[i])) > 1;
                EXPECT_EQ(off, 0u);
                ++rows;
            }
        }
    }
    EXPECT_EQ(rows, 172u);  // as many as the rows of the default sweep's results.csv
    // The light arc, each step's highlight.
    const std::vector<Variant> variants = {variant(Shading::Flat), variant(Shading::Gouraud), variant(Shading::Phong),
                                           variant(Shading::BlinnPhong)};
    const auto arc_cpu = light_sweep(test::gpu(), builtin("highlight"), variants, {16}, 90, 120.0, cpu);
    const auto arc_gpu = light_sweep(test::gpu(), builtin("highlight"), variants, {16}, 90, 120.0, gpu);
    ASSERT_EQ(arc_gpu.size(), arc_cpu.size());
    for (size_t i = 0; i < arc_cpu.size(); ++i)
        for (size_t k = 0; k < arc_cpu[i].peak.size(); ++k) {
            EXPECT_NEAR(arc_gpu[i].peak[k], arc_cpu[i].peak[k], 1e-6) << arc_cpu[i].shading << " step " << k;
            if (std::isnan(arc_cpu[i].centroid_x[k])) {
                EXPECT_TRUE(std::isnan(arc_gpu[i].centroid_x[k]));
                continue;
            }
            EXPECT_LT(std::hypot(arc_gpu[i].centroid_x[k] - arc_cpu[i].centroid_x[k], arc_gpu[i].centroid_y[k] - arc_cpu[i].centroid_y[k]), 0.01)
                << arc_cpu[i].shading << " step " << k;
        }
}

} // namespace
} // namespace shadelab
