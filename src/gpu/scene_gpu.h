// A prepared scene in GPU memory: the objects' vertices and indices (in shared blocks), the frame's
// uniform buffer, the objects' storage buffer, and the descriptor set that binds them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "mesh/back_faces.h"
#include "mesh/prepared.h"

namespace shadelab {

// std140/std430 mirrors of scene.glsl's FrameData, ObjectData and DrawData.
struct LightData {
    glm::vec4 position;  // w = 1: point light at xyz; w = 0: directional, xyz = -direction
    glm::vec4 ambient, diffuse, specular;
};
struct FrameData {
    glm::mat4 view_proj;
    glm::vec4 eye;
    LightData lights[SHADELAB_MAX_LIGHTS];
};
struct ObjectData {
    glm::mat4 model;
    glm::mat4 normal_matrix;
};
// The push constants of one draw: the object's material and its index into the objects buffer.
struct DrawData {
    glm::vec4 ambient, diffuse;
    glm::vec4 specular;  // rgb: ms, w: shininess
    uint32_t object = 0;
};
static_assert(sizeof(LightData) == 64 && sizeof(FrameData) == 80 + 64 * SHADELAB_MAX_LIGHTS && sizeof(ObjectData) == 128);
static_assert(offsetof(DrawData, object) == 48 && sizeof(DrawData) == kDrawDataSize);

// One object's share of a MeshBlock, and what its draw and its cull need.
struct GpuMesh {
    uint32_t block = 0;        // GpuScene::blocks[block] holds its vertices and indices
    int32_t base_vertex = 0;   // its first vertex in the block's vertex buffer (the draw's vertexOffset)
    uint32_t base_index = 0;   // its first index in the block's index buffer
    VkDeviceSize vertex_bytes = 0;  // its share of the block's vertex buffer
    // From base_index, two halves, each with room for every triangle: what is drawn, every triangle in
    // both until cull_back_faces writes fewer to one. Two, so that the next frame's cull can write one
    // half while the frame before it still reads the other (render_frames).
    uint32_t first = 0;   // the first index drawn, in the block: the start of one half
    uint32_t count = 0;   // indices drawn; 0 for a mesh without triangles, which has no share of a block
    bool mirrored = false;
    DrawData draw;        // pushed before its draw
    // For cull_back_faces: every triangle's indices and plane, and the mesh's number of each triangle
    // drawn, which turns gl_PrimitiveID back into the mesh's triangle for the oracle (kept up to date
    // only when asked for).
    std::vector<uint32_t> all_indices;
    FacePlanes faces;
    std::vector<uint32_t> drawn_triangles;
};

// The vertices and indices of consecutive objects, in one buffer each: a scene of many small objects
// takes two memory allocations instead of two for each (many GPUs allow 4096 in all), and its draws
// bind buffers once. A block holds as many objects as fit the device's largest allocation.
struct MeshBlock {
    Buffer vertices;
    Buffer indices;
};

struct GpuScene {
    Shading shading = Shading::Phong;  // flat meshes differ in layout, so the buffers are per variant
    std::vector<GpuMesh> meshes;
    std::vector<MeshBlock> blocks;
    Buffer frame;    // FrameData, persistently mapped
    Buffer objects;  // ObjectData[], persistently mapped
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
};

// The lights as the shaders read them; shared with the oracle so that both see the same light vectors.
LightData light_data(const Light& light);
FrameData frame_data(const Scene& scene, double aspect);
ObjectData object_data(const PreparedObject& object);
DrawData draw_data(const PreparedObject& object, uint32_t index);

// The scene's eye and lights, and its material if every object has the same one, for a pipeline to
// bake (PipelineKey::scene): the same floats frame_data and draw_data write to the buffers.
SceneConstants bake_scene(const PreparedScene& scene);

// Where every object's shininess, as the float the shaders get, is a whole number from 1 to 1024, which
// specular_power raises by repeated squaring: the bits of the largest (1 to 11). Otherwise, and with no
// objects, 0: specular_power calls pow (SceneConstants::shininess_bits).
int shininess_bits(const PreparedScene& scene);

// The flat variant's mesh: vertices {position, face normal, centroid}, and triangles in the mesh's order,
// each rotated (keeping its winding) so that its first index, the provoking vertex whose flat outputs
// the rasteriser keeps, is a vertex of its own that carries its face normal and centroid. The other two
// corners reuse a vertex at the same position (another triangle's, or one added for it), so the mesh has
// about one vertex per triangle instead of de-indexing's three: the bunny's vertex shader runs 81,446
// times instead of 208,998.
struct FlatMesh {
    std::vector<float> vertices;  // 9 floats a vertex
    std::vector<uint32_t> indices;
};
FlatMesh flat_mesh(const Mesh& mesh);

// Memory allocations upload_scene leaves to others besides two for each mesh block: the scene's frame
// and objects buffers, and the targets, readbacks and viewer images that live beside it.
inline constexpr uint64_t kAllocationsBesideMeshes = 16;

// Throws InputError if one object's vertices or indices exceed the device's largest allocation
// (Context::max_allocation), or the blocks need more memory allocations than the device allows
// (maxMemoryAllocationCount, less kAllocationsBesideMeshes); EnvironmentError if an allocation fails.
GpuScene upload_scene(const Context& ctx, const PipelineLayout& layout, const PreparedScene& scene, Shading shading,
                      double aspect);
void destroy_gpu_scene(const Context& ctx, GpuScene& scene);

// Rewrites half `half` (0 or 1) of each mesh's indices with the triangles that may face the
// scene's camera (mesh/back_faces.h), and points the meshes' `first` and `count` at it. Call it before
// recording a frame whenever the camera may have moved, and only while no submitted frame still reads
// that half. `number_triangles` also fills drawn_triangles, which only a frame that writes primitive
// IDs needs, and which then describe the frame culled last.
void cull_back_faces(GpuScene& gpu, const PreparedScene& scene, bool number_triangles, int half = 0);

} // namespace shadelab
