#include "gpu/scene_gpu.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numeric>

#include "mesh/normals.h"
#include "scene/transforms.h"
#include "util/error.h"

namespace shadelab {
namespace {

glm::vec4 rgb(const glm::dvec3& c, double w = 0.0) { return glm::vec4(glm::dvec4(c, w)); }

// A mesh as the variant draws it, before it has a place in a block.
struct MeshData {
    GpuMesh mesh;
    std::vector<float> vertices;
    uint32_t vertex_count = 0;
};

MeshData mesh_data(const PreparedObject& object, Shading shading) {
    MeshData d;
    GpuMesh& m = d.mesh;
    m.mirrored = object.mirrored;
    const Mesh& mesh = object.mesh;
    if (mesh.indices.empty()) return d;
    if (shading == Shading::Flat) {
        FlatMesh f = flat_mesh(mesh);  // the mesh's triangles in its order, so the planes below fit it too
        d.vertices = std::move(f.vertices);
        d.vertex_count = uint32_t(d.vertices.size() / 9);
        m.all_indices = std::move(f.indices);
    } else {
        d.vertices.reserve(mesh.positions.size() * 6);
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            const glm::vec3& p = mesh.positions[i];
            const glm::vec3& n = mesh.normals[i];
            d.vertices.insert(d.vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
        }
        d.vertex_count = uint32_t(mesh.positions.size());
        m.all_indices = mesh.indices;
    }
    m.count = uint32_t(m.all_indices.size());
    m.vertex_bytes = d.vertices.size() * sizeof(float);
    m.faces = face_planes(mesh.positions, mesh.indices);
    m.drawn_triangles.resize(m.all_indices.size() / 3);
    std::iota(m.drawn_triangles.begin(), m.drawn_triangles.end(), 0u);
    return d;
}

// How a message names object i: "objects[3]", or "objects[0] (bunny.obj)" where its mesh is read from
// a file (an OBJ rendered on its own is a scene of that one object).
std::string object_place(const PreparedScene& scene, size_t i) {
    std::string place = "objects[" + std::to_string(i) + "]";
    if (i < scene.scene.objects.size() && scene.scene.objects[i].mesh.primitive == Primitive::File)
        place += " (" + scene.scene.objects[i].mesh.file.filename().string() + ")";
    return place;
}

// What a block holds, or one mesh of it takes.
struct Fill {
    VkDeviceSize vertex_bytes = 0, index_bytes = 0;
    uint64_t vertices = 0, indices = 0;
};
Fill operator+(const Fill& a, const Fill& b) {
    return {a.vertex_bytes + b.vertex_bytes, a.index_bytes + b.index_bytes, a.vertices + b.vertices, a.indices + b.indices};
}

// Gives each mesh with triangles its block and its place in it, filling a block with consecutive
// meshes while its vertices and its indices (both halves) each fit one allocation and a draw can
// address them (vertexOffset is an int32_t, firstIndex a uint32_t). Returns what each block holds;
// throws InputError for a mesh that does not fit a block of its own.
std::vector<Fill> place_meshes(std::vector<MeshData>& meshes, const PreparedScene& scene, VkDeviceSize max_allocation) {
    auto fits = [max_allocation](const Fill& f) {
        return f.vertex_bytes <= max_allocation && f.index_bytes <= max_allocation && f.vertices <= uint64_t(INT32_MAX) &&
               f.indices <= uint64_t(UINT32_MAX);
    };
    std::vector<Fill> blocks;
    for (size_t i = 0; i < meshes.size(); ++i) {
        GpuMesh& m = meshes[i].mesh;
        if (m.count == 0) continue;
        const Fill own{m.vertex_bytes, 2 * VkDeviceSize(m.count) * sizeof(uint32_t), meshes[i].vertex_count, 2 * uint64_t(m.count)};
        if (!fits(own))
            throw InputError(object_place(scene, i) + ": its mesh of " + std::to_string(m.count / 3) + " triangles needs " +
                             bytes_text(own.vertex_bytes, true) + " of vertices and " + bytes_text(own.index_bytes, true) +
                             " of indices (each triangle's twice, for the cull), each in one allocation, and this device allows at most " +
                             bytes_text(max_allocation, false));
        if (blocks.empty() || !fits(blocks.back() + own)) blocks.emplace_back();
        Fill& fill = blocks.back();
        m.block = uint32_t(blocks.size() - 1);
        m.base_vertex = int32_t(fill.vertices);
        m.base_index = uint32_t(fill.indices);
        m.first = m.base_index;
        fill = fill + own;
    }
    return blocks;
}

// Creates the blocks and copies each mesh into its place: its vertices, and its indices into both
// halves. Each mesh's vertices are let go once copied.
void upload_blocks(const Context& ctx, GpuScene& g, std::vector<MeshData>& meshes, const std::vector<Fill>& blocks) {
    for (const Fill& b : blocks) {
        g.blocks.emplace_back();
        g.blocks.back().vertices = create_buffer(ctx, b.vertex_bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        g.blocks.back().indices = create_buffer(ctx, b.index_bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    }
    for (MeshData& d : meshes) {
        const GpuMesh& m = d.mesh;
        if (m.count == 0) continue;
        const MeshBlock& block = g.blocks[m.block];
        const VkDeviceSize stride = m.vertex_bytes / d.vertex_count;
        std::memcpy(static_cast<char*>(block.vertices.mapped) + VkDeviceSize(m.base_vertex) * stride, d.vertices.data(), m.vertex_bytes);
        std::vector<float>().swap(d.vertices);
        uint32_t* indices = static_cast<uint32_t*>(block.indices.mapped) + m.base_index;
        for (int half = 0; half < 2; ++half)
            std::memcpy(indices + half * m.count, m.all_indices.data(), m.count * sizeof(uint32_t));
    }
}

} // namespace

LightData light_data(const Light& light) {
    LightData d;
    d.position = light.type == LightType::Point ? rgb(light.position, 1.0) : rgb(-light.direction, 0.0);
    d.ambient = rgb(light.ambient);
    d.diffuse = rgb(light.diffuse);
    d.specular = rgb(light.specular);
    return d;
}

FrameData frame_data(const Scene& scene, double aspect) {
    FrameData f{};
    f.view_proj = glm::mat4(projection_matrix(scene.camera, aspect) * view_matrix(scene.camera));
    f.eye = rgb(scene.camera.eye, 1.0);
    for (size_t i = 0; i < scene.lights.size() && i < SHADELAB_MAX_LIGHTS; ++i) f.lights[i] = light_data(scene.lights[i]);
    return f;
}

ObjectData object_data(const PreparedObject& o) {
    ObjectData d;
    d.model = glm::mat4(o.model);
    d.normal_matrix = glm::mat4(glm::mat3(o.normal_matrix));
    return d;
}

DrawData draw_data(const PreparedObject& o, uint32_t index) {
    DrawData d;
    d.ambient = rgb(o.material.ambient);
    d.diffuse = rgb(o.material.diffuse);
    d.specular = rgb(o.material.specular, o.material.shininess);
    d.object = index;
    return d;
}

SceneConstants bake_scene(const PreparedScene& scene) {
    SceneConstants b;
    auto put = [&b](int id, const glm::vec4& v, int n) {
        for (int k = 0; k < n; ++k) b.values[size_t(id - SHADELAB_SPEC_EYE + k)] = v[k];
    };
    const FrameData f = frame_data(scene.scene, 1.0);  // the aspect only changes view_proj, not baked
    b.parts = SHADELAB_BAKED_FRAME;
    put(SHADELAB_SPEC_EYE, f.eye, 3);
    for (int i = 0; i < SHADELAB_MAX_LIGHTS; ++i) {
        const int id = SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i;
        put(id, f.lights[i].position, 4);
        put(id + 4, f.lights[i].ambient, 3);
        put(id + 7, f.lights[i].diffuse, 3);
        put(id + 10, f.lights[i].specular, 3);
    }
    if (scene.objects.empty()) return b;
    const DrawData first = draw_data(scene.objects.front(), 0);
    for (const PreparedObject& o : scene.objects) {
        const DrawData d = draw_data(o, 0);
        if (d.ambient != first.ambient || d.diffuse != first.diffuse || d.specular != first.specular) return b;
    }
    b.parts |= SHADELAB_BAKED_MATERIAL;
    put(SHADELAB_SPEC_MATERIAL, first.ambient, 3);
    put(SHADELAB_SPEC_MATERIAL + 3, first.diffuse, 3);
    put(SHADELAB_SPEC_MATERIAL + 6, first.specular, 4);
    return b;
}

int shininess_bits(const PreparedScene& scene) {
    uint32_t largest = 0;
    for (const PreparedObject& o : scene.objects) {
        const float n = draw_data(o, 0).specular.w;
        if (!(n == std::floor(n) && n >= 1.0f && n <= 1024.0f)) return 0;
        largest = std::max(largest, uint32_t(n));
    }
    return int(std::bit_width(largest));
}

FlatMesh flat_mesh(const Mesh& mesh) {
    const size_t triangles = mesh.indices.size() / 3;
    FlatMesh f;
    f.vertices.reserve(triangles * 9 * 11 / 10);
    f.indices.reserve(triangles * 3);
    // Vertex t is triangle t's provoking vertex; `at[i]` is a flat vertex at mesh vertex i's position.
    constexpr uint32_t kNone = UINT32_MAX;
    std::vector<uint32_t> at(mesh.positions.size(), kNone);
    std::vector<uint8_t> first(triangles, 0);  // which corner triangle t starts from
    auto push = [&](const glm::vec3& p, const glm::vec3& n, const glm::vec3& c) {
        f.vertices.insert(f.vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z, c.x, c.y, c.z});
    };
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t* idx = &mesh.indices[3 * t];
        // Start from a corner no flat vertex stands on yet, so that fewer corners need one added.
        uint8_t k = 0;
        while (k < 3 && at[idx[k]] != kNone) ++k;
        if (k == 3) k = 0;
        first[t] = k;
        const glm::vec3& p0 = mesh.positions[idx[0]];
        const glm::vec3& p1 = mesh.positions[idx[1]];
        const glm::vec3& p2 = mesh.positions[idx[2]];
        push(mesh.positions[idx[k]], face_normal(p0, p1, p2), (p0 + p1 + p2) / 3.0f);
        if (at[idx[k]] == kNone) at[idx[k]] = uint32_t(t);
    }
    for (size_t t = 0; t < triangles; ++t) {
        const uint32_t* idx = &mesh.indices[3 * t];
        f.indices.push_back(uint32_t(t));
        for (int j = 1; j < 3; ++j) {  // the other corners, in winding order
            const uint32_t i = idx[(first[t] + j) % 3];
            if (at[i] == kNone) {  // no triangle starts here: a vertex for its position only
                at[i] = uint32_t(f.vertices.size() / 9);
                push(mesh.positions[i], glm::vec3(0), glm::vec3(0));
            }
            f.indices.push_back(at[i]);
        }
    }
    return f;
}

GpuScene upload_scene(const Context& ctx, const PipelineLayout& layout, const PreparedScene& scene, Shading shading,
                      double aspect) {
    std::vector<MeshData> meshes;
    meshes.reserve(scene.objects.size());
    for (const PreparedObject& o : scene.objects) {
        meshes.push_back(mesh_data(o, shading));
        meshes.back().mesh.draw = draw_data(o, uint32_t(meshes.size() - 1));
    }
    const std::vector<Fill> blocks = place_meshes(meshes, scene, ctx.max_allocation);
    // Many GPUs allow 4096 allocations in all (lavapipe 2^32 - 1). Blocks make a scene that needs more
    // unlikely, but one that does is refused by name, with room left for the scene's own two buffers
    // and for the targets and readbacks beside it, instead of failing inside vkAllocateMemory.
    const uint64_t limit = ctx.properties.limits.maxMemoryAllocationCount;
    if (2 * uint64_t(blocks.size()) + kAllocationsBesideMeshes > limit)
        throw InputError("the scene's meshes need " + std::to_string(2 * uint64_t(blocks.size())) + " memory allocations (" +
                         std::to_string(blocks.size()) + " blocks of vertices and indices, of at most " + bytes_text(ctx.max_allocation, false) +
                         " each), and this device allows " + std::to_string(limit) + " in all, " +
                         std::to_string(kAllocationsBesideMeshes) + " of them kept for the rest");
    GpuScene g;
    g.shading = shading;
    try {
        upload_blocks(ctx, g, meshes, blocks);
        for (MeshData& d : meshes) g.meshes.push_back(std::move(d.mesh));

        FrameData frame = frame_data(scene.scene, aspect);
        g.frame = create_buffer_with(ctx, &frame, sizeof(frame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        std::vector<ObjectData> objects;
        for (const PreparedObject& o : scene.objects) objects.push_back(object_data(o));
        if (objects.empty()) objects.push_back(ObjectData{});  // a storage buffer may not be empty
        g.objects = create_buffer_with(ctx, objects.data(), objects.size() * sizeof(ObjectData), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

        // Two storage buffers: the objects, and the probe's where one is attached (attach_probe).
        std::array<VkDescriptorPoolSize, 2> sizes{{{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}}};
        create_single_set(ctx, sizes, layout.set_layout, g.pool, g.set);

        VkDescriptorBufferInfo frame_info{g.frame.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorBufferInfo objects_info{g.objects.buffer, 0, VK_WHOLE_SIZE};
        std::array<VkWriteDescriptorSet, 2> writes{};
        writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, g.set, SHADELAB_BINDING_FRAME, 0, 1,
                     VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, nullptr, &frame_info, nullptr};
        writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, g.set, SHADELAB_BINDING_OBJECTS, 0, 1,
                     VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &objects_info, nullptr};
        vkUpdateDescriptorSets(ctx.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    } catch (...) {
        destroy_gpu_scene(ctx, g);
        throw;
    }
    return g;
}

void cull_back_faces(GpuScene& g, const PreparedScene& scene, bool number_triangles, int half) {
    for (size_t i = 0; i < g.meshes.size() && i < scene.objects.size(); ++i) {
        GpuMesh& m = g.meshes[i];
        if (m.all_indices.empty()) continue;
        // The test is on the object's own planes, so the eye goes into object space instead.
        const glm::dvec4 eye = glm::inverse(scene.objects[i].model) * glm::dvec4(scene.scene.camera.eye, 1.0);
        m.first = m.base_index + (half ? uint32_t(m.all_indices.size()) : 0u);
        const uint32_t kept = keep_front_faces(m.faces, m.all_indices.data(), glm::vec3(glm::dvec3(eye) / eye.w),
                                               static_cast<uint32_t*>(g.blocks[m.block].indices.mapped) + m.first,
                                               number_triangles ? m.drawn_triangles.data() : nullptr);
        m.count = 3 * kept;
    }
}

void destroy_gpu_scene(const Context& ctx, GpuScene& g) {
    for (MeshBlock& b : g.blocks) {
        destroy_buffer(ctx, b.vertices);
        destroy_buffer(ctx, b.indices);
    }
    destroy_buffer(ctx, g.frame);
    destroy_buffer(ctx, g.objects);
    destroy_buffer(ctx, g.probe);
    if (g.pool) vkDestroyDescriptorPool(ctx.device, g.pool, nullptr);
    g = GpuScene{};
}

void attach_probe(const Context& ctx, GpuScene& g, uint32_t vertices) {
    destroy_buffer(ctx, g.probe);
    g.probe = create_buffer(ctx, sizeof(ProbeHeader) + VkDeviceSize(vertices) * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memset(g.probe.mapped, 0, size_t(g.probe.size));
    static_cast<ProbeHeader*>(g.probe.mapped)->pixel = glm::ivec4(-1, -1, 0, 0);
    VkDescriptorBufferInfo info{g.probe.buffer, 0, VK_WHOLE_SIZE};
    const VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, g.set, SHADELAB_BINDING_PROBE, 0, 1,
                                     VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &info, nullptr};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
}

} // namespace shadelab
