#include "mesh/optimize.h"

#include <meshoptimizer.h>

namespace shadelab {

bool fans_out(const std::vector<uint32_t>& indices, size_t vertices) {
    // meshopt_optimizeVertexCache rescores every live triangle of each vertex in its cache after each
    // triangle it emits, so a vertex that k triangles share costs it about k²: the apex of a fan of
    // 100,000 triangles took 6 s. Summed over the vertices, the squared counts are about 18 a triangle on
    // a closed mesh of valence 6 and 20 on a UV sphere (whose poles are fans of `segments`); 64 leaves
    // room for those and for small fans in a large mesh.
    std::vector<uint64_t> uses(vertices, 0);
    for (uint32_t v : indices) ++uses[v];
    uint64_t squares = 0;
    for (uint64_t k : uses) squares += k * k;
    return squares > 64 * uint64_t(indices.size() / 3);
}

void optimize_mesh(Mesh& mesh) {
    if (mesh.indices.empty() || mesh.positions.empty()) return;
    const size_t vertices = mesh.positions.size();
    std::vector<uint32_t>& idx = mesh.indices;
    // Tipsify (the FIFO variant) emits each vertex's triangles in one fan, in linear time whatever the
    // valence, but in the order they come in; a spatial sort first puts a fan's triangles in order
    // around it. On a fan of 20,000 given in a stride of 7: 1.09 vertices a triangle (the table's
    // 1.06, the input's 2.1) in 3 ms instead of 270. Only where the table's cost would blow up.
    if (fans_out(idx, vertices)) {
        const std::vector<uint32_t> given = idx;  // the sort is not documented to work in place
        meshopt_spatialSortTriangles(idx.data(), given.data(), idx.size(), &mesh.positions[0].x, vertices, sizeof(glm::vec3));
        meshopt_optimizeVertexCacheFifo(idx.data(), idx.data(), idx.size(), vertices, 16);
    } else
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
