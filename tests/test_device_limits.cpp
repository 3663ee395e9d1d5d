// What a device cannot hold is refused by name before Vulkan is asked: a target or an object larger
// than one allocation, a scene needing more allocations than the device allows; and objects share
// allocations while they fit one. The limits are lowered on a copy of the test
// context (the same device), so that lavapipe's generous ones do not hide the arithmetic.
#include <set>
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

// Three spheres of 32 rings and 64, 48 and 32 segments: 2 + 31 * (segments + 1) vertices of 6 floats
// (2017, 1521, 1025) and 62 * segments triangles (3968, 2976, 1984), whose indices take 24 bytes a
// triangle in the two halves the cull writes (95,232 for the first). They differ, so that a draw that
// reads another object's vertices draws another picture. The target is small enough (64x48 floats,
// 48 KiB) for the limits below.
const char* const kThreeSpheres = R"({"camera": {"eye": [0, 0, 7]}, "objects": [
    {"mesh": {"primitive": "sphere", "segments": 64, "rings": 32}},
    {"mesh": {"primitive": "sphere", "segments": 48, "rings": 32}, "translate": [2.2, 0, 0]},
    {"mesh": {"primitive": "sphere", "segments": 32, "rings": 32}, "translate": [-2.2, 0, 0]}]})";
constexpr int32_t kSphereVertices[] = {2017, 1521, 1025};
constexpr uint32_t kSphereIndices[] = {3968 * 3, 2976 * 3, 1984 * 3};
constexpr VkDeviceSize kSphereIndexBytes = 2 * kSphereIndices[0] * sizeof(uint32_t);  // the largest buffer of one

RenderOptions small_target(bool write_ids = false) {
    RenderOptions options = test::options_for(Shading::Phong);
    options.width = 64;
    options.height = 48;
    options.write_ids = write_ids;
    return options;
}

TEST_F(GpuTest, ObjectsShareABlockWhileTheyFitOneAllocation) {
    const PreparedScene scene = prepare_scene(test::scene_from(kThreeSpheres));
    const RenderOptions options = small_target(true);
    Renderer packed = create_renderer(test::gpu(), scene, options);
    ASSERT_EQ(packed.gpu.meshes.size(), 3u);
    EXPECT_EQ(packed.gpu.blocks.size(), 1u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(packed.gpu.meshes[i].vertex_bytes, kSphereVertices[i] * 6 * sizeof(float));
    EXPECT_EQ(packed.gpu.meshes[2].base_vertex, kSphereVertices[0] + kSphereVertices[1]);
    EXPECT_EQ(packed.gpu.meshes[2].base_index, 2 * (kSphereIndices[0] + kSphereIndices[1]));
    render_frames(packed, 1);
    const Readback one_block = read_back(packed);
    destroy_renderer(packed);

    // Room for the largest sphere's indices, not any two spheres': a block for each, and the same picture.
    Context small = test::gpu();
    small.max_allocation = kSphereIndexBytes;
    Renderer split = create_renderer(small, scene, options);
    EXPECT_EQ(split.gpu.blocks.size(), 3u);
    EXPECT_EQ(split.gpu.meshes[2].block, 2u);
    EXPECT_EQ(split.gpu.meshes[2].base_vertex, 0);
    EXPECT_EQ(split.gpu.meshes[2].base_index, 0u);
    render_frames(split, 1);
    const Readback three_blocks = read_back(split);
    destroy_renderer(split);
    size_t differing = 0;
    for (size_t i = 0; i < one_block.color.pixels.size(); ++i)
        differing += three_blocks.color.pixels[i] != one_block.color.pixels[i] || three_blocks.ids[i] != one_block.ids[i];
    EXPECT_EQ(differing, 0u) << "pixels whose colour or ID differs";
    // All three are in the picture, so the comparison covers each one's offsets.
    std::set<uint32_t> objects;
    for (const glm::uvec2& id : one_block.ids) objects.insert(id.x);
    EXPECT_EQ(objects, (std::set<uint32_t>{0, 1, 2, 3}));  // 0: the background
}

TEST_F(GpuTest, AnObjectPastTheLargestAllocationIsRefusedByName) {
    const PreparedScene scene = prepare_scene(test::scene_from(kThreeSpheres));
    Context small = test::gpu();
    small.max_allocation = kSphereIndexBytes - 1;
    EXPECT_EQ(renderer_error(small, scene, small_target()),
              "objects[0]: its mesh of 3968 triangles needs 48 KiB of vertices and 93 KiB of indices (each triangle's twice, for "
              "the cull), each in one allocation, and this device allows at most 92 KiB");
    // An OBJ's mesh is named by its file too: the icosahedron's 20 triangles need 480 bytes of indices,
    // and a 4x4 target 256 bytes.
    const PreparedScene obj = prepare_obj(test::data_dir() + "/icosahedron.obj");
    RenderOptions tiny = small_target();
    tiny.width = tiny.height = 4;
    small.max_allocation = 479;
    const std::string message = renderer_error(small, obj, tiny);
    EXPECT_EQ(message.substr(0, 55), "objects[0] (icosahedron.obj): its mesh of 20 triangles ") << message;
}

TEST_F(GpuTest, AScenePastTheAllocationCountIsRefusedByName) {
    // A block for each sphere, two allocations each, and 16 left for the rest: 22 in all.
    const PreparedScene scene = prepare_scene(test::scene_from(kThreeSpheres));
    Context small = test::gpu();
    small.max_allocation = kSphereIndexBytes;
    small.properties.limits.maxMemoryAllocationCount = 21;
    EXPECT_EQ(renderer_error(small, scene, small_target()),
              "the scene's meshes need 6 memory allocations (3 blocks of vertices and indices, of at most 93 KiB each), and this "
              "device allows 21 in all, 16 of them kept for the rest");
    small.properties.limits.maxMemoryAllocationCount = 22;  // exactly enough
    Renderer r = create_renderer(small, scene, small_target());
    destroy_renderer(r);
}

TEST_F(GpuTest, ATargetPastTheLargestAllocationIsRefusedByName) {
    // A 64x64 float target is 64 KiB, and so is its readback buffer. No objects, whose meshes would
    // be checked against the limit too.
    const PreparedScene scene = prepare_scene(test::scene_from(R"({"objects": []})"));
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
