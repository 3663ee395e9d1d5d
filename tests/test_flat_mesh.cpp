// flat_mesh: the flat variant's indexed mesh, where each triangle's provoking vertex is its own.
#include <gtest/gtest.h>

#include "gpu/scene_gpu.h"
#include "mesh/normals.h"
#include "mesh/primitives.h"

namespace shadelab {
namespace {

glm::vec3 attribute(const FlatMesh& f, uint32_t vertex, int which) {
    const float* v = &f.vertices[size_t(vertex) * 9 + size_t(which) * 3];
    return {v[0], v[1], v[2]};
}

// Every triangle keeps its corners in winding order, starts from vertex t (no other triangle starts
// there) carrying its face normal and centroid, and the mesh has at most one vertex per triangle plus
// one per mesh vertex.
void expect_provoking_mesh(const Mesh& mesh) {
    const FlatMesh f = flat_mesh(mesh);
    const size_t triangles = mesh.indices.size() / 3;
    ASSERT_EQ(f.indices.size(), mesh.indices.size());
    ASSERT_EQ(f.vertices.size() % 9, 0u);
    const size_t vertices = f.vertices.size() / 9;
    EXPECT_GE(vertices, triangles);
    EXPECT_LE(vertices, triangles + mesh.positions.size());
    for (size_t t = 0; t < triangles; ++t) {
        ASSERT_EQ(f.indices[3 * t], t);
        for (int j = 0; j < 3; ++j) ASSERT_LT(f.indices[3 * t + j], vertices);
        const glm::vec3 p0 = mesh.positions[mesh.indices[3 * t]];
        const glm::vec3 p1 = mesh.positions[mesh.indices[3 * t + 1]];
        const glm::vec3 p2 = mesh.positions[mesh.indices[3 * t + 2]];
        const glm::vec3 q[3] = {attribute(f, f.indices[3 * t], 0), attribute(f, f.indices[3 * t + 1], 0),
                                attribute(f, f.indices[3 * t + 2], 0)};
        // The same positions, rotated: q starts at one of p's corners and follows p's order.
        const glm::vec3 p[3] = {p0, p1, p2};
        int k = 0;
        while (k < 3 && p[k] != q[0]) ++k;
        ASSERT_LT(k, 3) << "triangle " << t;
        EXPECT_EQ(q[1], p[(k + 1) % 3]) << "triangle " << t;
        EXPECT_EQ(q[2], p[(k + 2) % 3]) << "triangle " << t;
        EXPECT_EQ(attribute(f, uint32_t(t), 1), face_normal(p0, p1, p2)) << "triangle " << t;
        EXPECT_EQ(attribute(f, uint32_t(t), 2), (p0 + p1 + p2) / 3.0f) << "triangle " << t;
    }
}

TEST(FlatMesh, SphereTorusCubePlane) {
    expect_provoking_mesh(make_sphere(24, 12));
    expect_provoking_mesh(make_torus(1.0, 0.4, 16, 8));
    expect_provoking_mesh(make_cube());
    expect_provoking_mesh(make_plane(3));
}

// Triangles that pile onto the same three positions, each rotated: all but three must start where
// another triangle already does, and every corner reuses a vertex.
TEST(FlatMesh, TrianglesPiledOnOnePosition) {
    Mesh pile;
    pile.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (int r = 0; r < 60; ++r)
        pile.indices.insert(pile.indices.end(), {0, 1, 2, 1, 2, 0, 2, 0, 1});
    expect_provoking_mesh(pile);
    EXPECT_EQ(flat_mesh(pile).vertices.size() / 9, pile.triangle_count());
}

// About one vertex per triangle, not de-indexing's three.
TEST(FlatMesh, AboutOneVertexPerTriangle) {
    const Mesh sphere = make_sphere(64, 32);
    const FlatMesh f = flat_mesh(sphere);
    EXPECT_LT(f.vertices.size() / 9, sphere.indices.size() / 3 * 11 / 10);
}

TEST(FlatMesh, EmptyMesh) {
    const FlatMesh f = flat_mesh(Mesh{});
    EXPECT_TRUE(f.vertices.empty());
    EXPECT_TRUE(f.indices.empty());
}

} // namespace
} // namespace shadelab
