// The CPU parts of `shadelab compare`: tessellation levels and levels of detail, mesh subdivision, the
// recommendation.
#include <algorithm>

#include <gtest/gtest.h>

#include "compare/results.h"
#include "compare/scenes.h"
#include "mesh/primitives.h"
#include "util/error.h"

namespace shadelab {
namespace {

TEST(CompareLevels, GeometricFromCoarseToFine) {
    EXPECT_EQ(geometric_levels(8, 256, 6), (std::vector<int>{8, 16, 32, 64, 128, 256}));
    EXPECT_EQ(geometric_levels(8, 256, 1), (std::vector<int>{8}));
    EXPECT_EQ(geometric_levels(8, 8, 3), (std::vector<int>{8}));  // repeats dropped
}

TEST(CompareLevels, LevelSetsSegmentsAndRings) {
    SweepScene s;
    s.scene.objects.resize(1);
    s.scene.objects[0].mesh.primitive = Primitive::Sphere;
    EXPECT_EQ(prepare_at_level(s, {8}).objects[0].mesh.triangle_count(), make_sphere(8, 4).triangle_count());
    EXPECT_EQ(prepare_at_level(s, {64}).objects[0].mesh.triangle_count(), make_sphere(64, 32).triangle_count());
    s.scene.objects[0].mesh.primitive = Primitive::Cube;
    EXPECT_EQ(prepare_at_level(s, {32}).objects[0].mesh.triangle_count(), 12u * 16u);
}

TEST(CompareSubdivide, SplitsEachTriangleIntoKSquaredOnTheSameSurface) {
    const Mesh cube = make_cube();
    const Mesh m = subdivide(cube, 3);
    EXPECT_EQ(m.triangle_count(), cube.triangle_count() * 9);
    double area = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        area += 0.5 * glm::length(n);
        // Same winding as the face it came from: the cross product points along the face normal.
        EXPECT_GT(glm::dot(n, m.normals[m.indices[t]]), 0);
        EXPECT_LE(glm::max(glm::max(std::abs(a.x), std::abs(a.y)), std::abs(a.z)), 1.0f + 1e-6f);
    }
    EXPECT_NEAR(area, 24.0, 1e-4);
    EXPECT_EQ(subdivide(cube, 1).triangle_count(), cube.triangle_count());
}

// The split makes (k + 1)(k + 2) / 2 vertices a triangle, so the cube's 12 pass the limit of 2^25 at
// k = 2364 (33,573,540) and not at 2363 (33,545,160). The refusal comes before any vertex is made.
TEST(CompareSubdivide, RefusesASplitPastTheVertexLimitBeforeMakingIt) {
    try {
        subdivide(make_cube(), 2364);
        ADD_FAILURE() << "split";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "12 triangles, each split into 2364x2364, would make 33573540 vertices, at most 33554432");
    }
}

// A scene's steps: its primitives on the tessellations, its meshes from files on the details, both from
// coarse to fine; a scene of both pairs them, the shorter list's finest repeated.
TEST(CompareLevels, EachObjectOnItsOwnAxisAtTheSameStep) {
    SweepScene prims;
    prims.scene.objects.resize(1);
    const auto steps = [](const std::vector<Level>& levels) {
        std::vector<std::pair<int, double>> out;
        for (const Level& l : levels) out.emplace_back(l.tessellation, l.detail);
        return out;
    };
    EXPECT_EQ(steps(sweep_levels(prims, {32, 8, 16}, {1, 0.5})), (std::vector<std::pair<int, double>>{{8, 1.0}, {16, 1.0}, {32, 1.0}}));
    SweepScene files = prims;
    files.scene.objects[0].mesh.primitive = Primitive::File;
    LodChain chain;
    for (double share : {1.0, 0.5, 0.25}) chain.levels.push_back({share, {}, 0, false});
    files.chains = {std::make_shared<const LodChain>(chain)};
    std::vector<double> skipped;
    const auto file_steps = sweep_levels(files, {8, 16}, {1, 0.125, 0.5, 0.25}, &skipped);
    ASSERT_EQ(file_steps.size(), 3u);  // 1/8: the chain stops at 1/4
    EXPECT_EQ(file_steps[0].detail, 0.25);
    EXPECT_EQ(file_steps[2].detail, 1.0);
    EXPECT_EQ(skipped, std::vector<double>{0.125});
    SweepScene both = files;
    both.scene.objects.resize(2);  // a sphere beside the mesh
    both.chains.push_back(nullptr);
    EXPECT_EQ(steps(sweep_levels(both, {8, 16, 32, 64}, {0.5, 1})),
              (std::vector<std::pair<int, double>>{{8, 0.5}, {16, 1.0}, {32, 1.0}, {64, 1.0}}));
    EXPECT_EQ(level_text(both, {16, 0.25}), "tessellation 16, detail 1/4");
    EXPECT_EQ(level_text(files, {16, 0.25}), "detail 1/4");
    EXPECT_EQ(level_text(prims, {16, 0.25}), "tessellation 16");
}

Row row(const std::string& scene, const std::string& shading, double rmse, double ms, uint64_t invocations) {
    Row r;
    r.scene = scene;
    r.shading = shading;
    r.error.rmse = rmse;
    r.wall_ms = r.wall_ms_p10 = ms;
    r.fragment_invocations = invocations;
    r.error.compared = 1000;
    return r;
}

TEST(CompareRecommend, CheapestThatMeetsTheTargetPerScene) {
    const std::vector<Row> rows = {row("a", "flat", 0.05, 0.1, 10), row("a", "phong", 0.004, 0.5, 10), row("a", "gouraud", 0.009, 0.3, 20),
                                   row("a", "blinn", 0.009, 0.3, 15), row("b", "flat", 0.2, 0.1, 1)};
    const auto recs = recommend(rows, 0.01);
    ASSERT_EQ(recs.size(), 2u);
    ASSERT_TRUE(recs[0].row);
    EXPECT_EQ(recs[0].row->shading, "blinn");  // same time as gouraud, fewer invocations
    EXPECT_FALSE(recs[1].row);                 // nothing in b meets 0.01
    const auto j = recommendation_json(rows, 0.01);
    EXPECT_EQ(j["scenes"]["a"]["shading"], "blinn");
    EXPECT_TRUE(j["scenes"]["b"].is_null());
}

TEST(CompareRecommend, NeverAPictureWithNaN) {
    // The cheapest row's RMSE is within the target, but its picture holds NaN; another's RMSE is NaN itself
    // (as a results.json from before non-finite pixels were counted could hold). Neither is recommended.
    Row nan_pixels = row("a", "mine", 0.001, 0.1, 1);
    nan_pixels.error.nonfinite = 3;
    const std::vector<Row> rows = {nan_pixels, row("a", "nan", std::nan(""), 0.2, 1), row("a", "phong", 0.005, 0.5, 1)};
    const auto recs = recommend(rows, 0.01);
    ASSERT_EQ(recs.size(), 1u);
    ASSERT_TRUE(recs[0].row);
    EXPECT_EQ(recs[0].row->shading, "phong");
}

TEST(CompareRecommend, NeverAPictureThatMissesTheReference) {
    // RMSE 0 over no pixel at all (a variant that discards them all), and over 400 pixels where 600
    // are covered by one image only; the row that covers as the reference does is recommended, slower.
    Row none = row("a", "discard", 0.0, 0.1, 1);
    none.error.compared = 0;
    none.error.coverage_mismatch = 2340;
    Row few = row("a", "inside", 0.0, 0.2, 1);
    few.error.compared = 400;
    few.error.coverage_mismatch = 600;
    Row covers = row("a", "phong", 0.005, 0.5, 1);
    covers.error.coverage_mismatch = 999;  // just fewer than its 1000 compared
    const auto recs = recommend({none, few, covers}, 0.01);
    ASSERT_TRUE(recs.at(0).row);
    EXPECT_EQ(recs[0].row->shading, "phong");
    EXPECT_FALSE(recommend({none, few}, 0.01).at(0).row);
}

// Per variant, the cheapest of its own rows: the level of detail each needs.
TEST(CompareRecommend, PerVariantTheCheapestOfItsOwnRows) {
    std::vector<Row> rows;
    for (double detail : {0.25, 0.5, 1.0}) {
        rows.push_back(row("bunny", "phong", detail == 0.25 ? 0.02 : 0.005, 1.0 + detail, 10));
        rows.push_back(row("bunny", "gouraud", detail == 1.0 ? 0.008 : 0.03, 0.5 + detail, 10));
        rows.back().detail = rows[rows.size() - 2].detail = detail;
    }
    rows.push_back(row("sphere", "phong", 0.5, 1, 1));
    const auto recs = recommend_per_variant(rows, 0.01);
    ASSERT_EQ(recs.size(), 3u);  // the sphere has Phong's rows only
    EXPECT_EQ(recs[0].scene, "bunny");
    EXPECT_EQ(recs[0].shading, "phong");
    ASSERT_TRUE(recs[0].row);
    EXPECT_EQ(recs[0].row->detail, 0.5);  // 1/4 misses the target
    EXPECT_EQ(recs[1].shading, "gouraud");
    ASSERT_TRUE(recs[1].row);
    EXPECT_EQ(recs[1].row->detail, 1.0);
    EXPECT_EQ(recs[2].scene, "sphere");
    EXPECT_FALSE(recs[2].row);
    const auto j = recommendation_json(rows, 0.01);
    EXPECT_EQ(j["per_variant"][0]["choice"]["detail"], 0.5);
    EXPECT_TRUE(j["per_variant"][0]["choice"]["tessellation"].is_null());
}

// A row that meets any target, at a cost (its 10th percentile) of `ms`, with `invocations` in all and
// `triangles`.
Row timed(const std::string& shading, int level, double ms, uint64_t invocations, uint64_t triangles) {
    Row r = row("a", shading, 0.001, ms, invocations);
    r.tessellation = level;
    r.triangles = triangles;
    return r;
}

TEST(CompareRecommend, WithinTheTimingNoiseTheFewestInvocationsWin) {
    const double edge = 1 + kTimingNoise;
    // Costlier by a little less than the noise, with fewer invocations: chosen, and said why.
    auto recs = recommend({timed("gouraud", 64, 1.0, 500, 100), timed("phong", 32, edge - 0.001, 400, 50)}, 0.01);
    EXPECT_EQ(recs.at(0).row->shading, "phong");
    EXPECT_EQ(recs[0].reason, "2 configurations are within the timing noise of 10% of the fastest (gouraud at tessellation 64, 1.000 ms): "
                              "the fewest invocations");
    // A little more than the noise: the fastest.
    recs = recommend({timed("gouraud", 64, 1.0, 500, 100), timed("phong", 32, edge + 0.001, 400, 50)}, 0.01);
    EXPECT_EQ(recs.at(0).row->shading, "gouraud");
    EXPECT_EQ(recs[0].reason, "the fastest; the next is 10.1% slower, past the timing noise of 10%");
    // Equal invocations: the fewer triangles; equal in both: the first in the rows.
    recs = recommend({timed("flat", 16, 1.0, 400, 48), timed("gouraud", 8, 1.01, 400, 12), timed("phong", 8, 1.02, 400, 14)}, 0.01);
    EXPECT_EQ(recs.at(0).row->shading, "gouraud");
    EXPECT_EQ(recs[0].reason, "3 configurations are within the timing noise of 10% of the fastest (flat at tessellation 16, 1.000 ms): "
                              "the fewest triangles of those with the fewest invocations");
    recs = recommend({timed("phong", 8, 1.02, 400, 12), timed("gouraud", 8, 1.0, 400, 12)}, 0.01);
    EXPECT_EQ(recs.at(0).row->shading, "phong");
    EXPECT_EQ(recs[0].reason, "2 configurations are within the timing noise of 10% of the fastest (gouraud at tessellation 8, 1.000 ms): "
                              "the first swept of those with the fewest invocations and triangles");
    recs = recommend({timed("phong", 8, 1.0, 400, 12)}, 0.01);
    EXPECT_EQ(recs.at(0).reason, "the only configuration that meets the target");
}

TEST(CompareRecommend, TheCostIsThe10thPercentileNotTheMedian) {
    // B's median is the least, but a machine busy elsewhere moves the median: by their 10th
    // percentiles, A is the fastest and B is 20% past it.
    Row a = timed("A", 8, 1.0, 400, 12), b = timed("B", 8, 1.2, 300, 12);
    a.wall_ms = 1.5;
    b.wall_ms = 1.3;
    EXPECT_EQ(recommend({a, b}, 0.01).at(0).row->shading, "A");
}

TEST(CompareRecommend, TheNoiseIsMeasuredFromTheFastestThatMeetsTheTarget) {
    // A chain, each within the noise of the next but the ends not of each other: costs 1.00, 1.08 and
    // 1.16 ms, the costlier with fewer invocations. Row by row, a choice would end on whichever the
    // order left last; held to the fastest, B (within 10% of A, with fewer invocations than A) wins in
    // every order, and C (16% from A) never does.
    std::vector<Row> rows = {timed("A", 8, 1.00, 300, 10), timed("B", 8, 1.08, 200, 10), timed("C", 8, 1.16, 100, 10),
                             row("a", "fast-but-wrong", 0.5, 0.5, 1)};  // no band from a row that misses the target
    const auto by_name = [](const Row& x, const Row& y) { return x.shading < y.shading; };
    std::sort(rows.begin(), rows.end(), by_name);
    int orders = 0;
    do {
        const auto recs = recommend(rows, 0.01);
        ASSERT_EQ(recs.size(), 1u);
        EXPECT_EQ(recs[0].row->shading, "B");
        ++orders;
    } while (std::next_permutation(rows.begin(), rows.end(), by_name));
    EXPECT_EQ(orders, 24);
}

TEST(CompareResults, RowsRoundTripThroughJson) {
    Row r = row("s", "phong", 0.01, 1.5, 7);
    r.tessellation = 32;
    r.error.coverage_mismatch = 12;
    r.error.nonfinite = 5;
    r.reference = "analytic ray-cast";
    const Row back = row_from_json(row_json(r), "x.json");
    EXPECT_EQ(back.error.nonfinite, 5);
    r.wall_ms_p10 = 1.25;
    r.wall_ms_p90 = 2.5;
    r.timed_frames = 140;
    const Row spread = row_from_json(row_json(r), "x.json");
    EXPECT_EQ(spread.wall_ms_p10, 1.25);
    EXPECT_EQ(spread.wall_ms_p90, 2.5);
    EXPECT_EQ(spread.timed_frames, 140);
    nlohmann::json unspread = row_json(r);
    for (const char* key : {"wall_ms_p10", "wall_ms_p90", "timed_frames"}) unspread.erase(key);  // from before the spread was kept
    const Row before = row_from_json(unspread, "x.json");
    EXPECT_EQ(before.wall_ms_p10, 1.5);  // no spread about the median
    EXPECT_EQ(before.wall_ms_p90, 1.5);
    EXPECT_EQ(before.timed_frames, 0);
    nlohmann::json old = row_json(r);
    old.erase("nonfinite_pixels");  // results.json from before the count: read as none
    EXPECT_EQ(row_from_json(old, "x.json").error.nonfinite, 0);
    EXPECT_EQ(back.scene, "s");
    EXPECT_EQ(back.tessellation, 32);
    EXPECT_EQ(back.error.coverage_mismatch, 12);
    EXPECT_EQ(back.error.rmse, 0.01);
    EXPECT_THROW(row_from_json(nlohmann::json::object(), "x.json"), InputError);
    // A mesh from a file: a detail and its error in pixels, no tessellation (null, read back as 0).
    r.tessellation = 0;
    r.detail = 0.125;
    r.geometric_error_px = 0.75;
    const nlohmann::json mesh = row_json(r);
    EXPECT_TRUE(mesh["tessellation"].is_null());
    const Row mesh_back = row_from_json(mesh, "x.json");
    EXPECT_EQ(mesh_back.detail, 0.125);
    EXPECT_EQ(mesh_back.geometric_error_px, 0.75);
    EXPECT_EQ(mesh_back.tessellation, 0);
    nlohmann::json neither = mesh;
    neither["detail"] = nullptr;
    EXPECT_THROW(row_from_json(neither, "x.json"), InputError);
}

} // namespace
} // namespace shadelab
