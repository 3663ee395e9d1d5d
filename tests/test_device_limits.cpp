// What a device cannot hold is refused by name before Vulkan is asked: a target larger than one
// allocation, a scene with more objects than allocations. The limits are lowered on a copy of the test
// context (the same device), so that lavapipe's generous ones do not hide the arithmetic.
#include <string>

#include <gtest/gtest.h>

#include "gpu_test_env.h"
#include "oracle_check.h"
#include "render/renderer.h"
#include "util/error.h"

namespace shadelab {
namespace {

using test::GpuTest;

// The message of the InputError that create_renderer throws; fails the test if it throws nothing.
std::string renderer_error(Context& ctx, const PreparedScene& scene, const RenderOptions& options) {
    try {
        Renderer r = create_renderer(ctx, scene, options);
        destroy_renderer(r);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "create_renderer accepted what the device cannot hold";
    return "";
}

TEST_F(GpuTest, AScenePastTheAllocationCountIsRefusedByName) {
    // Three objects need two allocations each, and 16 are left for the rest: 22 in all.
    const PreparedScene scene = prepare_scene(test::scene_from(R"({"objects": [{}, {"translate": [2, 0, 0]}, {"translate": [-2, 0, 0]}]})"));
    Context small = test::gpu();
    small.properties.limits.maxMemoryAllocationCount = 21;
    EXPECT_EQ(renderer_error(small, scene, test::options_for(Shading::Phong)),
              "the scene has 3 objects, and this device allows 21 memory allocations in all, two for each object: at most 2");
    small.properties.limits.maxMemoryAllocationCount = 22;  // exactly enough
    Renderer r = create_renderer(small, scene, test::options_for(Shading::Phong));
    destroy_renderer(r);
}

TEST_F(GpuTest, ATargetPastTheLargestAllocationIsRefusedByName) {
    // A 64x64 float target is 64 KiB, and so is its readback buffer.
    const PreparedScene scene = prepare_scene(test::scene_from("{}"));
    RenderOptions options = test::options_for(Shading::Flat);
    options.width = options.height = 64;
    options.write_ids = false;
    Context small = test::gpu();
    small.max_allocation = 64 * 64 * 16 - 1;
    EXPECT_EQ(renderer_error(small, scene, options),
              "--size 64x64: its colour target needs 64 KiB in one allocation, and this device allows at most 63 KiB");
    small.max_allocation = 64 * 64 * 16;
    Renderer r = create_renderer(small, scene, options);
    destroy_renderer(r);
}

} // namespace
} // namespace shadelab
