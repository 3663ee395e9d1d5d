#include "gpu/scene_gpu.h"

#include <algorithm>
#include <array>

#include "mesh/normals.h"

namespace shadelab {
namespace {

glm::vec4 rgb(const glm::dvec3& c, double w = 0.0) { return glm::vec4(glm::dvec4(c, w)); }

GpuMesh upload_mesh(const Context& ctx, const PreparedObject& object, Shading shading) {
    GpuMesh m;
    m.mirrored = object.mirrored;
    const Mesh& mesh = object.mesh;
    if (shading == Shading::Flat) {
        std::vector<float> v = flat_vertices(mesh);
        m.count = uint32_t(mesh.indices.size());
        if (m.count == 0) return m;
        m.vertices = create_buffer_with(ctx, v.data(), v.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        return m;
    }
    std::vector<float> v;
    v.reserve(mesh.positions.size() * 6);
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const glm::vec3& n = mesh.normals[i];
        v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    m.count = uint32_t(mesh.indices.size());
    if (m.count == 0) return m;
    m.vertices = create_buffer_with(ctx, v.data(), v.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    m.indices = create_buffer_with(ctx, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    return m;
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

std::vector<float> flat_vertices(const Mesh& mesh) {
    std::vector<float> v;
    v.reserve(mesh.indices.size() * 9);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3& p0 = mesh.positions[mesh.indices[t]];
        const glm::vec3& p1 = mesh.positions[mesh.indices[t + 1]];
        const glm::vec3& p2 = mesh.positions[mesh.indices[t + 2]];
        const glm::vec3 n = face_normal(p0, p1, p2);
        const glm::vec3 c = (p0 + p1 + p2) / 3.0f;
        for (const glm::vec3* p : {&p0, &p1, &p2}) v.insert(v.end(), {p->x, p->y, p->z, n.x, n.y, n.z, c.x, c.y, c.z});
    }
    return v;
}

GpuScene upload_scene(const Context& ctx, const PipelineLayout& layout, const PreparedScene& scene, Shading shading,
                      double aspect) {
    GpuScene g;
    g.shading = shading;
    try {
        for (const PreparedObject& o : scene.objects) {
            g.meshes.push_back(upload_mesh(ctx, o, shading));
            g.meshes.back().draw = draw_data(o, uint32_t(g.meshes.size() - 1));
        }

        FrameData frame = frame_data(scene.scene, aspect);
        g.frame = create_buffer_with(ctx, &frame, sizeof(frame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        std::vector<ObjectData> objects;
        for (const PreparedObject& o : scene.objects) objects.push_back(object_data(o));
        if (objects.empty()) objects.push_back(ObjectData{});  // a storage buffer may not be empty
        g.objects = create_buffer_with(ctx, objects.data(), objects.size() * sizeof(ObjectData), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

        std::array<VkDescriptorPoolSize, 2> sizes{{{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}}};
        VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pool.maxSets = 1;
        pool.poolSizeCount = uint32_t(sizes.size());
        pool.pPoolSizes = sizes.data();
        VK_CHECK(vkCreateDescriptorPool(ctx.device, &pool, nullptr, &g.pool));
        VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        alloc.descriptorPool = g.pool;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &layout.set_layout;
        VK_CHECK(vkAllocateDescriptorSets(ctx.device, &alloc, &g.set));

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

void destroy_gpu_scene(const Context& ctx, GpuScene& g) {
    for (GpuMesh& m : g.meshes) {
        destroy_buffer(ctx, m.vertices);
        destroy_buffer(ctx, m.indices);
    }
    destroy_buffer(ctx, g.frame);
    destroy_buffer(ctx, g.objects);
    if (g.pool) vkDestroyDescriptorPool(ctx.device, g.pool, nullptr);
    g = GpuScene{};
}

} // namespace shadelab
