// meshoptimizer's passes at load time: the same triangles in a cache-friendlier order, in linear time
// even around a vertex that very many triangles share.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include "mesh/optimize.h"
#include "mesh/primitives.h"

namespace shadelab {
namespace {

// k triangles around an apex, given in a stride of 7 (k not a multiple of 7): every triangle once,
// none beside the one before.
Mesh strided_fan(int k) {
    Mesh fan;
    fan.positions.emplace_back(0, 0, 1);
    for (int i = 0; i < k; ++i) fan.positions.emplace_back(std::cos(2 * std::numbers::pi * i / k), std::sin(2 * std::numbers::pi * i / k), 0);
    for (int t = 0; t < k; ++t) {
        const int j = int(int64_t(t) * 7 % k);
        fan.indices.insert(fan.indices.end(), {0u, uint32_t(1 + j), uint32_t(1 + (j + 1) % k)});
    }
    return fan;
}

// Vertex loads a triangle for a FIFO cache of `size` entries (the average cache miss ratio).
double misses_per_triangle(const std::vector<uint32_t>& indices, size_t size) {
    std::deque<uint32_t> cache;
    size_t misses = 0;
    for (uint32_t v : indices) {
        if (std::find(cache.begin(), cache.end(), v) != cache.end()) continue;
        ++misses;
        cache.push_back(v);
        if (cache.size() > size) cache.pop_front();
    }
    return double(misses) / double(indices.size() / 3);
}

// Each triangle as its three corners' positions, rotated to start at the least, and all of them sorted:
// what the optimiser must keep (winding included), whatever order and indices it chose.
std::vector<std::array<float, 9>> triangles_of(const Mesh& m) {
    std::vector<std::array<float, 9>> out;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        std::array<std::array<float, 3>, 3> c;
        for (int k = 0; k < 3; ++k) c[k] = {m.positions[m.indices[t + k]].x, m.positions[m.indices[t + k]].y, m.positions[m.indices[t + k]].z};
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        out.push_back({c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]});
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(OptimizeMesh, OnlyAFanTakesTheLinearPass) {
    // A closed mesh has about 6 triangles at a vertex, 36 squared against 64 a triangle; a UV sphere's
    // poles are fans of `segments`, which its many triangles outweigh.
    for (const Mesh& m : {make_sphere(64, 32), make_sphere(1024, 512), make_torus(1.0, 0.5, 64, 32)})
        EXPECT_FALSE(fans_out(m.indices, m.positions.size()));
    // The apex's k squared and each rim vertex's 2 squared, against 64 k: equal at k = 60, over at 61.
    EXPECT_FALSE(fans_out(strided_fan(60).indices, 61));
    EXPECT_TRUE(fans_out(strided_fan(61).indices, 62));
}

TEST(OptimizeMesh, AFanKeepsItsTrianglesAndIsPutInOrderAroundItsApex) {
    const Mesh fan = strided_fan(2000);
    ASSERT_TRUE(fans_out(fan.indices, fan.positions.size()));
    Mesh m = fan;
    optimize_mesh(m);
    EXPECT_EQ(m.positions.size(), fan.positions.size());
    EXPECT_EQ(triangles_of(m), triangles_of(fan));
    // Given in a stride of 7, each triangle loads its two rim vertices: 2 a triangle (and the apex once).
    // In order around the apex each rim vertex is loaded once, for two triangles: a little over 1.
    // (meshoptimizer's own figure in optimize.cpp is 1.09.)
    EXPECT_GT(misses_per_triangle(fan.indices, 16), 2.0);
    EXPECT_LT(misses_per_triangle(m.indices, 16), 1.2);
}

TEST(OptimizeMesh, AClosedMeshKeepsItsTrianglesAndLoadsFewerVertices) {
    const Mesh sphere = make_sphere(64, 32);
    Mesh m = sphere;
    optimize_mesh(m);
    EXPECT_EQ(triangles_of(m), triangles_of(sphere));
    // As made, row by row, a cache of 16 cannot keep a row of 65 vertices for the next: each vertex is
    // loaded twice, about 1 a triangle (a closed mesh has twice as many triangles as vertices, so 0.5
    // is the floor).
    EXPECT_GT(misses_per_triangle(sphere.indices, 16), 0.95);
    EXPECT_LT(misses_per_triangle(m.indices, 16), 0.8);
}

} // namespace
} // namespace shadelab
