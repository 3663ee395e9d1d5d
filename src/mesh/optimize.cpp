#include "mesh/optimize.h"

#include <meshoptimizer.h>

namespace shadelab {

void optimize_mesh(Mesh& mesh) {
    if (mesh.indices.empty() || mesh.positions.empty()) return;
    const size_t vertices = mesh.positions.size();
    std::vector<uint32_t>& idx = mesh.indices;
    meshopt_optimizeVertexCache(idx.data(), idx.data(), idx.size(), vertices);
    meshopt_optimizeOverdraw(idx.data(), idx.data(), idx.size(), &mesh.positions[0].x, vertices, sizeof(glm::vec3), 1.05f);

    // One remap for both streams, so positions and normals stay paired.
    std::vector<uint32_t> remap(vertices);
    const size_t unique = meshopt_optimizeVertexFetchRemap(remap.data(), idx.data(), idx.size(), vertices);
    meshopt_remapIndexBuffer(idx.data(), idx.data(), idx.size(), remap.data());
    std::vector<glm::vec3> p(unique);
    meshopt_remapVertexBuffer(p.data(), mesh.positions.data(), vertices, sizeof(glm::vec3), remap.data());
    mesh.positions = std::move(p);
    if (mesh.normals.size() == vertices) {
        std::vector<glm::vec3> n(unique);
        meshopt_remapVertexBuffer(n.data(), mesh.normals.data(), vertices, sizeof(glm::vec3), remap.data());
        mesh.normals = std::move(n);
    }
}

} // namespace shadelab
