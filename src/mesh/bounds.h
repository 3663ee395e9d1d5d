// A mesh's bounding sphere, as framing and level of detail measure a mesh.
#pragma once
#include <algorithm>

#include "mesh/mesh.h"

namespace shadelab {

struct BoundingSphere {
    glm::dvec3 center{0.0};
    double radius = 0;
};

// The centre of the mesh's bounding box, and the distance from it to the farthest vertex (0 for no
// vertices), in double precision.
inline BoundingSphere bounding_sphere(const Mesh& mesh) {
    BoundingSphere s;
    if (mesh.positions.empty()) return s;
    glm::dvec3 lo(mesh.positions[0]), hi(mesh.positions[0]);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    s.center = 0.5 * (lo + hi);
    for (const glm::vec3& p : mesh.positions) s.radius = std::max(s.radius, glm::length(glm::dvec3(p) - s.center));
    return s;
}

} // namespace shadelab
