// `shadelab compare` on the GPU: the figures its story rests on, measured and asserted with a margin.
#include <cstdio>

#include <gtest/gtest.h>

#include "compare/results.h"
#include "compare/sweep.h"
#include "gpu_test_env.h"
#include "render/auto_tessellation.h"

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
        s.frames = 1;
        return s;
    }
    static Row run(const SweepScene& scene, Shading shading, int level) {
        const Reference ref = make_reference(test::gpu(), scene, variant(shading), settings());
        Shot shot;
        return measure(test::gpu(), scene, variant(shading), level, ref, settings(), shot);
    }
};

TEST_F(CompareTest, GouraudLosesTheTightHighlightOnTheCoarsestMeshAndPhongKeepsIt) {
    // Measured at 128x128: Gouraud 0.997 (the highlight is gone), Phong 0.012.
    const SweepScene scene = builtin("highlight");
    const Row gouraud = run(scene, Shading::Gouraud, 8);
    const Row phong = run(scene, Shading::Phong, 8);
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
                const Row row = measure(test::gpu(), scene, variant(s), level, ref, settings(), shot);
                EXPECT_LT(row.error.rmse, previous) << name << " " << to_string(s) << " at " << level;
                previous = row.error.rmse;
                EXPECT_GT(row.wall_ms, 0);
                EXPECT_GT(row.fragment_invocations, 0u);
            }
        }
    }
}

TEST_F(CompareTest, PhongOnCreasedCubeMatchesTheAnalyticCube) {
    // The creased cube's face normals are the surface's own: Phong is exact up to float rounding.
    const Row row = run(builtin("cube-creased"), Shading::Phong, 8);
    EXPECT_LT(row.error.max_err, 1.0 / 255.0);
    EXPECT_EQ(row.error.coverage_mismatch, 0);
}

TEST_F(CompareTest, RecommendationMeetsItsTarget) {
    const SweepScene scene = builtin("highlight");
    std::vector<Row> rows;
    for (Shading s : {Shading::Gouraud, Shading::Phong})
        for (int level : {8, 32, 128}) rows.push_back(run(scene, s, level));
    const double target = 0.01;
    const auto recs = recommend(rows, target);
    ASSERT_EQ(recs.size(), 1u);
    ASSERT_TRUE(recs[0].row.has_value());
    EXPECT_LE(recs[0].row->error.rmse, target);
    for (const Row& r : rows)
        if (r.error.rmse <= target) EXPECT_LE(recs[0].row->wall_ms, r.wall_ms);
}

TEST_F(CompareTest, LightArcShowsGouraudPoppingAndPhongSteady) {
    // Measured at 128x128, 30 steps over 120 degrees, tessellation 16: peak CV Gouraud about 2, Phong 0.002.
    const auto series = light_sweep(test::gpu(), builtin("highlight"), {variant(Shading::Gouraud), variant(Shading::Phong)}, 16, 30,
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
                const Row row = measure(test::gpu(), scene, variant(s), level, ref, settings(), shot);
                EXPECT_LE(row.error.rmse, target) << name << " " << to_string(s) << " at " << level;
                std::printf("auto %s %s target %.3f: level %d, rmse %.5f\n", name, to_string(s), target, level, row.error.rmse);
            }
        }
    }
}

} // namespace
} // namespace shadelab
