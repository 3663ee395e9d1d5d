#include "render/scene_bounds.h"

#include <algorithm>

#include "mesh/primitives.h"

namespace shadelab {

double primitive_vertex_count(const MeshSpec& spec) {
    switch (spec.primitive) {
    case Primitive::Sphere: return sphere_vertex_count(spec.segments, spec.rings);
    case Primitive::Icosphere: return icosphere_vertex_count(spec.subdivisions);
    case Primitive::Torus: return torus_vertex_count(spec.segments, spec.rings);
    case Primitive::Cube: return cube_vertex_count();
    case Primitive::Plane: return plane_vertex_count(spec.subdivisions);
    case Primitive::File: return 0;
    }
    return 0;
}

double world_radius(const Mesh& mesh, const glm::dmat4& model) {
    if (mesh.positions.empty()) return 0;
    const auto world = [&](const glm::vec3& p) { return glm::dvec3(model * glm::dvec4(glm::dvec3(p), 1.0)); };
    glm::dvec3 lo = world(mesh.positions[0]), hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        const glm::dvec3 w = world(p);
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius2 = 0;
    for (const glm::vec3& p : mesh.positions) {
        const glm::dvec3 d = world(p) - centre;
        radius2 = std::max(radius2, glm::dot(d, d));
    }
    return std::sqrt(radius2);
}

} // namespace shadelab
