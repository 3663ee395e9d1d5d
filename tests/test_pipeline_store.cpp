// The pipeline store (gpu/pipeline_store.h): one pipeline for each key, told apart by everything it is
// built from, and a sweep that draws the same pictures through it as without it.
#include <cmath>
#include <set>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "compare/sweep.h"
#include "gpu/pipeline_store.h"
#include "gpu/shaders.h"
#include "gpu_test_env.h"
#include "util/scope.h"

namespace shadelab {
namespace {

using test::GpuTest;

TEST_F(GpuTest, ThePipelineStoreBuildsEachKeyOnce) {
    PipelineStore store = create_pipeline_store(test::gpu());
    const AtScopeEnd destroy{[&] { destroy_pipeline_store(test::gpu(), store); }};
    const PipelineKey phong{Shading::Phong, 1, SHADELAB_TERM_ALL, false};
    const VkPipeline first = store_pipeline(test::gpu(), store, phong);
    EXPECT_EQ(store_pipeline(test::gpu(), store, phong), first);
    EXPECT_EQ(store.pipelines.size(), 1u);

    // Each field a pipeline is built from makes another one.
    PipelineKey specular = phong;
    specular.terms = SHADELAB_TERM_SPECULAR;
    PipelineKey ids = phong;
    ids.write_ids = true;
    PipelineKey blinn = phong;
    blinn.shading = Shading::BlinnPhong;
    PipelineKey two_lights = phong;
    two_lights.light_count = 2;
    PipelineKey eight_bits = phong;
    eight_bits.color_format = kColorFormat8;
    PipelineKey baked = phong;
    baked.scene.parts = SHADELAB_BAKED_FRAME;
    baked.scene.values[0] = 1.0f;
    PipelineKey moved = baked;
    moved.scene.values[0] = 2.0f;
    std::set<VkPipeline> seen{first};
    for (const PipelineKey& k : {specular, ids, blinn, two_lights, eight_bits, baked, moved}) {
        const VkPipeline p = store_pipeline(test::gpu(), store, k);
        EXPECT_TRUE(seen.insert(p).second) << "a pipeline came back for another key";
        EXPECT_EQ(store_pipeline(test::gpu(), store, k), p);
    }
    EXPECT_EQ(store.pipelines.size(), 8u);

    // Run-time SPIR-V is part of the key: the reference shader for phong's fragment stage is another pipeline.
    const auto frag = builtin_spirv("reference.frag");
    const auto vert = builtin_spirv("reference.vert");
    const VkPipeline reference = store_pipeline(test::gpu(), store, phong, {vert, frag});
    EXPECT_FALSE(seen.count(reference));
    EXPECT_EQ(store_pipeline(test::gpu(), store, phong, {vert, frag}), reference);
    EXPECT_EQ(store.pipelines.size(), 9u);
}

TEST(PipelineStoreKey, TellsApartWhatPlainEqualityWouldNot) {
    PipelineKey a{Shading::Phong, 1, SHADELAB_TERM_ALL, false};
    a.scene.values[0] = std::nanf("");
    EXPECT_EQ(store_key(a, {}), store_key(a, {}));  // a NaN constant finds its own pipeline
    PipelineKey zero = a, minus_zero = a;
    zero.scene.values[0] = 0.0f;
    minus_zero.scene.values[0] = -0.0f;
    EXPECT_NE(store_key(zero, {}), store_key(minus_zero, {}));
    // The same words split differently between the two stages are other code.
    const std::vector<uint32_t> words = {1, 2, 3};
    const std::span<const uint32_t> all(words), head = all.first(1), tail = all.last(2), none;
    EXPECT_NE(store_key(a, {all, none}), store_key(a, {none, all}));
    EXPECT_NE(store_key(a, {head, tail}), store_key(a, {all.first(2), all.last(1)}));
}

// Every built-in variant at two levels of the highlight scene, measured twice, by renderers that build
// their own pipelines and by renderers that share the store's: the same pixels, the same figures. The
// second level's renderers take the pipelines the first level's left in the store after they were
// destroyed (the validation layer would report a destroyed one in use).
TEST_F(GpuTest, ASweepDrawsTheSamePicturesThroughThePipelineStore) {
    SweepScene scene;
    for (SweepScene& s : builtin_scenes(test::output_dir() + "/compare-scenes"))
        if (s.name == "highlight") scene = s;
    ASSERT_EQ(scene.name, "highlight");
    PipelineStore store = create_pipeline_store(test::gpu());
    const AtScopeEnd destroy{[&] { destroy_pipeline_store(test::gpu(), store); }};
    SweepSettings own, shared;
    own.width = own.height = shared.width = shared.height = 64;
    shared.pipelines = &store;
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
        const Variant v{to_string(s), s, {}, {}};
        const Reference ref_own = make_reference(test::gpu(), scene, v, own);
        const Reference ref_shared = make_reference(test::gpu(), scene, v, shared);
        ASSERT_EQ(ref_shared.shot.color.pixels, ref_own.shot.color.pixels) << v.name << "'s reference";
        for (int level : {8, 16}) {
            SCOPED_TRACE(v.name + " at " + std::to_string(level));
            Shot shot_own, shot_shared;
            const Row a = measure(test::gpu(), scene, v, {level}, ref_own, own, shot_own);
            const Row b = measure(test::gpu(), scene, v, {level}, ref_shared, shared, shot_shared);
            EXPECT_EQ(shot_shared.color.pixels, shot_own.color.pixels);
            EXPECT_EQ(shot_shared.heat, shot_own.heat);
            EXPECT_EQ(b.error.rmse, a.error.rmse);
            EXPECT_EQ(b.peak_err, a.peak_err);
        }
    }
    // Per variant: colour with IDs and specular-only, for the reference and the levels, and the
    // reference's ray-cast pair: 2 + 2 pipelines, except that Phong's reference is already there.
    EXPECT_EQ(store.pipelines.size(), 4u * 2u + 2u * 2u);
}

} // namespace
} // namespace shadelab
