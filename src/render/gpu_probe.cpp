#include "render/gpu_probe.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "util/error.h"

namespace shadelab {
namespace {

const ProbeHeader& header(const Renderer& r) {
    if (!r.gpu.probe.mapped) throw std::logic_error("internal: the renderer has no probe");
    return *static_cast<const ProbeHeader*>(r.gpu.probe.mapped);
}

glm::dvec3 d3(const glm::vec4& v) { return glm::dvec3(glm::vec3(v)); }

} // namespace

void set_probe_pixel(Renderer& r, int x, int y) {
    auto& h = const_cast<ProbeHeader&>(header(r));
    h.pixel = glm::ivec4(x, y, 0, 0);
    h.count = glm::uvec4(0);
}

std::optional<GpuProbe> read_probe(const Renderer& r) {
    const ProbeHeader& h = header(r);
    const uint32_t count = h.count.x;
    if (count == 0) return std::nullopt;
    if (count > SHADELAB_PROBE_FRAGMENTS)
        throw EnvironmentError("the probe pixel was shaded " + std::to_string(count) + " times, more than the " +
                               std::to_string(SHADELAB_PROBE_FRAGMENTS) + " it keeps");
    // Depth is tested LESS, so the pixel shows the nearest; of equal depths, the first drawn, which
    // the shaders' order of arrival need not be: the nearest with the lowest object and triangle.
    const ProbeFragmentData* best = &h.fragments[0];
    for (uint32_t i = 1; i < count; ++i) {
        const ProbeFragmentData& f = h.fragments[i];
        if (f.position.w < best->position.w ||
            (f.position.w == best->position.w && (f.id.x < best->id.x || (f.id.x == best->id.x && f.id.y < best->id.y))))
            best = &f;
    }
    GpuProbe p;
    p.x = h.pixel.x;
    p.y = h.pixel.y;
    p.fragments = count;
    p.object = best->id.x;
    if (p.object >= r.gpu.meshes.size()) throw EnvironmentError("internal: the probe recorded object " + std::to_string(p.object));
    // gl_PrimitiveID counts the triangles drawn, which culling on the CPU made fewer.
    const GpuMesh& mesh = r.gpu.meshes[p.object];
    p.triangle = best->id.y < mesh.drawn_triangles.size() ? mesh.drawn_triangles[best->id.y] : best->id.y;
    p.depth = best->position.w;
    p.position = d3(best->position);
    p.normal = d3(best->normal);
    p.normal_length = best->normal.w;
    p.eye = d3(best->eye);
    for (uint32_t i = 0; i < best->id.z && i < SHADELAB_MAX_LIGHTS; ++i) {
        const ProbeLightData& l = best->lights[i];
        p.lights.push_back({d3(l.l), double(l.l.w), double(l.cosines.x), double(l.cosines.y), d3(l.ambient), d3(l.diffuse),
                            d3(l.specular)});
    }
    p.sum = d3(best->sum);
    p.value = d3(best->value);
    if (r.options.shading == Shading::Gouraud && 3 * size_t(p.triangle) + 2 < mesh.all_indices.size()) {
        const auto* colors = reinterpret_cast<const glm::vec4*>(static_cast<const char*>(r.gpu.probe.mapped) + sizeof(ProbeHeader));
        for (int k = 0; k < 3; ++k)
            p.vertex_colors[size_t(k)] = d3(colors[uint32_t(mesh.base_vertex) + mesh.all_indices[3 * size_t(p.triangle) + size_t(k)]]);
    }
    return p;
}

} // namespace shadelab
