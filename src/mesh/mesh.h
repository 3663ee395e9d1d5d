// Triangle meshes as the GPU draws them: indexed, with one normal per vertex, in object space.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

// Triangles are counter-clockwise seen from outside. normals is empty (no normals yet) or one per position.
struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<uint32_t> indices;  // three per triangle, each < positions.size()

    size_t triangle_count() const { return indices.size() / 3; }
};

} // namespace shadelab
