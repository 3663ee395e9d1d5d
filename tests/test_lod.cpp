// Level of detail: meshoptimizer's simplifier run from the authored mesh, its error estimate set against
// distances sampled between the meshes, and the projection of that error into pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <vector>

#include "mesh/bounds.h"
#include "mesh/lod.h"
#include "mesh/normals.h"
#include "mesh/obj.h"
#include "mesh/primitives.h"
#include "render/auto_detail.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace shadelab {
namespace {

using glm::dvec3;

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

// Ericson's closest point on a triangle (Real-Time Collision Detection, 5.1.5).
dvec3 closest_on_triangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
    const dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// The distance from a point to a mesh, through a uniform grid of the mesh's triangles: cells are
// searched in growing shells until the best distance found is within the shell searched.
struct DistanceGrid {
    const Mesh& mesh;
    dvec3 lo;
    double cell;
    int n;
    std::vector<std::vector<uint32_t>> cells;

    explicit DistanceGrid(const Mesh& m, int resolution = 48) : mesh(m), n(resolution), cells(size_t(resolution) * resolution * resolution) {
        dvec3 hi(m.positions[0]);
        lo = hi;
        for (const glm::vec3& p : m.positions) {
            lo = glm::min(lo, dvec3(p));
            hi = glm::max(hi, dvec3(p));
        }
        cell = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / n * (1 + 1e-9);
        for (uint32_t t = 0; t < m.triangle_count(); ++t) {
            dvec3 a(m.positions[m.indices[3 * t]]), b(m.positions[m.indices[3 * t + 1]]), c(m.positions[m.indices[3 * t + 2]]);
            const glm::ivec3 from = index(glm::min(a, glm::min(b, c))), to = index(glm::max(a, glm::max(b, c)));
            for (int x = from.x; x <= to.x; ++x)
                for (int y = from.y; y <= to.y; ++y)
                    for (int z = from.z; z <= to.z; ++z) cells[size_t((x * n + y) * n + z)].push_back(t);
        }
    }
    glm::ivec3 index(const dvec3& p) const { return glm::clamp(glm::ivec3(glm::floor((p - lo) / cell)), glm::ivec3(0), glm::ivec3(n - 1)); }
    double distance(const dvec3& p) const {
        const glm::ivec3 c = index(p);
        double best = std::numeric_limits<double>::infinity();
        for (int r = 0; r < n; ++r) {
            for (int x = std::max(0, c.x - r); x <= std::min(n - 1, c.x + r); ++x)
                for (int y = std::max(0, c.y - r); y <= std::min(n - 1, c.y + r); ++y)
                    for (int z = std::max(0, c.z - r); z <= std::min(n - 1, c.z + r); ++z) {
                        if (std::max({std::abs(x - c.x), std::abs(y - c.y), std::abs(z - c.z)}) != r) continue;  // the shell only
                        for (uint32_t t : cells[size_t((x * n + y) * n + z)]) {
                            const dvec3 q = closest_on_triangle(p, dvec3(mesh.positions[mesh.indices[3 * t]]),
                                                                dvec3(mesh.positions[mesh.indices[3 * t + 1]]),
                                                                dvec3(mesh.positions[mesh.indices[3 * t + 2]]));
                            best = std::min(best, glm::length(p - q));
                        }
                    }
            // Everything outside the shells searched is at least r cells from p's cell.
            if (best <= r * cell) break;
        }
        return best;
    }
};

// The largest distance, both ways, between the meshes: from points sampled on each triangle of `a` (its
// corners, edge midpoints and centroid) to `b`, and from `b`'s vertices to `a`. A sampled (lower) estimate
// of the Hausdorff distance.
double sampled_distance(const Mesh& a, const Mesh& b) {
    const DistanceGrid to_b(b), to_a(a);
    double out = 0;
    for (size_t t = 0; t < a.indices.size(); t += 3) {
        const dvec3 p(a.positions[a.indices[t]]), q(a.positions[a.indices[t + 1]]), r(a.positions[a.indices[t + 2]]);
        for (const dvec3& s : {p, q, r, (p + q) / 2.0, (q + r) / 2.0, (r + p) / 2.0, (p + q + r) / 3.0}) out = std::max(out, to_b.distance(s));
    }
    for (const glm::vec3& v : b.positions) out = std::max(out, to_a.distance(dvec3(v)));
    return out;
}

// The largest corner angle of any triangle, in degrees.
int caps_over(const Mesh& m, double degrees) {
    int count = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const dvec3 p[3] = {dvec3(m.positions[m.indices[t]]), dvec3(m.positions[m.indices[t + 1]]), dvec3(m.positions[m.indices[t + 2]])};
        for (int i = 0; i < 3; ++i) {
            const dvec3 u = glm::normalize(p[(i + 1) % 3] - p[i]), v = glm::normalize(p[(i + 2) % 3] - p[i]);
            if (std::acos(std::clamp(glm::dot(u, v), -1.0, 1.0)) > glm::radians(degrees)) {
                ++count;
                break;
            }
        }
    }
    return count;
}

TEST(Lod, ChainHalvesTheTrianglesFromTheAuthoredMesh) {
    const Mesh sphere = make_sphere(64, 32);
    const LodChain chain = build_lod_chain(sphere);
    ASSERT_EQ(chain.levels.size(), 7u) << chain.stall;
    EXPECT_TRUE(chain.stall.empty());
    EXPECT_EQ(chain.levels[0].share, 1.0);
    EXPECT_EQ(chain.levels[0].error, 0.0);
    EXPECT_EQ(chain.levels[0].mesh.indices, sphere.indices);
    std::set<std::tuple<float, float, float>> authored;
    for (const glm::vec3& p : sphere.positions) authored.emplace(p.x, p.y, p.z);
    for (size_t i = 1; i < chain.levels.size(); ++i) {
        const LodLevel& l = chain.levels[i];
        EXPECT_EQ(l.share, std::ldexp(1.0, -int(i)));
        EXPECT_FALSE(l.sloppy);
        EXPECT_TRUE(reached(l, sphere.triangle_count()));
        EXPECT_LE(double(l.mesh.triangle_count()), 1.5 * sphere.triangle_count() * l.share);
        EXPECT_GT(l.error, chain.levels[i - 1].error) << "level " << i;
        // The simplifier moves no vertex: each level's vertices are authored ones, and each is used.
        std::vector<bool> used(l.mesh.positions.size(), false);
        for (uint32_t v : l.mesh.indices) used[v] = true;
        EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](bool u) { return u; }));
        for (const glm::vec3& p : l.mesh.positions) EXPECT_TRUE(authored.count({p.x, p.y, p.z}));
        // The authored normals come with their vertices.
        ASSERT_EQ(l.mesh.normals.size(), l.mesh.positions.size());
        for (size_t v = 0; v < l.mesh.positions.size(); ++v) EXPECT_NEAR(glm::dot(l.mesh.normals[v], glm::normalize(l.mesh.positions[v])), 1.0, 1e-5);
    }
}

// meshopt_simplify's error is a quadric estimate in units of the mesh's extent; times
// meshopt_simplifyScale it is in object units. Sampled both ways between the level and the authored
// mesh, the largest distance measured 1.29-1.58 times the estimate on the sphere and 1.11-2.13 on the
// bunny: the estimate is below the sampled distance, and within a factor 2.5 of it.
TEST(Lod, ErrorEstimateAgainstTheSampledDistance) {
    std::vector<std::pair<const char*, Mesh>> meshes = {{"sphere", make_sphere(64, 32)}, {"torus", make_torus(1.0, 0.4, 48, 24)}};
    for (const auto& [name, mesh] : meshes) {
        for (double share : {0.5, 0.125, 1.0 / 32}) {
            const LodLevel l = simplify_to(mesh, share);
            const double sampled = sampled_distance(l.mesh, mesh);
            EXPECT_GE(sampled, l.error) << name << " at " << share_text(share);
            EXPECT_LE(sampled, 2.5 * l.error) << name << " at " << share_text(share);
            std::printf("%s at %s: %zu triangles, estimate %.5f, sampled %.5f (x%.2f)\n", name, share_text(share).c_str(),
                        l.mesh.triangle_count(), l.error, sampled, sampled / l.error);
        }
    }
}

// Caps (a corner near 180 degrees) are flipped away: on a curved surface a cap stands across the surface
// and drags its vertices' angle-weighted normals sideways, which showed as dark specks on the bunny.
TEST(Lod, LevelsHaveNoCapsWhereAFlipCanRemoveThem) {
    if (!std::filesystem::exists(kBunny)) GTEST_SKIP() << kBunny << " is missing (Debian's glmark2-data)";
    const Mesh bunny = load_obj(kBunny);
    // The simplifier left 103 triangles over 170 degrees at 1/2 of the bunny, and 247 over 160.
    const LodLevel half = simplify_to(bunny, 0.5);
    EXPECT_EQ(caps_over(half.mesh, 170), 0);
    EXPECT_LE(caps_over(half.mesh, 160), 10);
    // Flips keep the surface: the distance to the authored mesh is still within the estimate's bound.
    const double sampled = sampled_distance(simplify_to(bunny, 1.0 / 16).mesh, bunny);
    EXPECT_LE(sampled, 2.5 * simplify_to(bunny, 1.0 / 16).error);
}

// Where a position has more than two vertices (here every triangle has its own three), meshopt_simplify
// cannot collapse it and stalls; the sloppy simplifier, which clusters positions on a grid instead, makes
// the level, with its error reported. The chain stops where neither makes fewer triangles, and says so.
TEST(Lod, AStalledSimplifierIsSaidAndTheSloppyOneReportsItsError) {
    const Mesh welded = make_icosphere(3);
    Mesh unwelded;
    for (uint32_t v : welded.indices) {
        unwelded.indices.push_back(uint32_t(unwelded.positions.size()));
        unwelded.positions.push_back(welded.positions[v]);
    }
    const LodLevel half = simplify_to(unwelded, 0.5);
    EXPECT_TRUE(half.sloppy);
    EXPECT_TRUE(reached(half, unwelded.triangle_count()));
    EXPECT_GT(half.error, 0.0);
    EXPECT_FALSE(simplify_to(welded, 0.5).sloppy);  // the same surface, welded, simplifies
    const LodChain chain = build_lod_chain(unwelded);
    ASSERT_GE(chain.levels.size(), 2u);
    EXPECT_LT(chain.levels.size(), 7u);
    EXPECT_NE(chain.stall.find("made no fewer"), std::string::npos) << chain.stall;
    for (size_t i = 1; i < chain.levels.size(); ++i)
        EXPECT_LT(chain.levels[i].mesh.triangle_count(), chain.levels[i - 1].mesh.triangle_count());
    // A mesh too small to halve again: the chain stops with a reason, not at an empty level.
    const LodChain cube = build_lod_chain(make_cube());
    ASSERT_FALSE(cube.levels.empty());
    EXPECT_FALSE(cube.stall.empty());
    EXPECT_GE(cube.levels.back().mesh.triangle_count(), 4u);
}

TEST(Lod, SceneReaderKeys) {
    const auto parse = [](const std::string& json) { return parse_scene(json, "lod.json", "/models").objects.at(0).mesh; };
    const MeshSpec fixed = parse(R"({"objects": [{"mesh": {"file": "bunny.obj", "detail": 0.25}}]})");
    EXPECT_EQ(fixed.detail, 0.25);
    EXPECT_FALSE(fixed.auto_detail);
    const MeshSpec automatic = parse(R"({"objects": [{"mesh": {"file": "bunny.obj", "detail": "auto", "max_error_px": 2}}]})");
    EXPECT_TRUE(automatic.auto_detail);
    EXPECT_EQ(automatic.max_error_px, 2.0);
    EXPECT_EQ(parse(R"({"objects": [{"mesh": {"file": "bunny.obj", "detail": "auto"}}]})").max_error_px, 0.5);
    EXPECT_EQ(parse(R"({"objects": [{"mesh": {"file": "bunny.obj"}}]})").detail, 1.0);
    const auto message = [](const std::string& json) {
        try {
            parse_scene(json, "lod.json", "/models");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"file": "b.obj", "detail": 0}}]})"),
              "lod.json: objects[0].mesh.detail: must be \"auto\" or a share of the authored triangles in (0, 1]");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"file": "b.obj", "detail": 1.5}}]})"),
              "lod.json: objects[0].mesh.detail: must be \"auto\" or a share of the authored triangles in (0, 1]");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"file": "b.obj", "detail": "fine"}}]})"),
              "lod.json: objects[0].mesh.detail: must be \"auto\" or a share of the authored triangles in (0, 1]");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"file": "b.obj", "max_error_px": 1}}]})"),
              "lod.json: objects[0].mesh.max_error_px: needs \"detail\": \"auto\"");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"file": "b.obj", "detail": "auto", "max_error_px": -1}}]})"),
              "lod.json: objects[0].mesh.max_error_px: must be > 0 (pixels)");
    EXPECT_EQ(message(R"({"objects": [{"mesh": {"primitive": "sphere", "detail": 0.5}}]})"),
              "lod.json: objects[0].mesh.detail: unknown key for a sphere");
}

TEST(Lod, ShareText) {
    EXPECT_EQ(share_text(1.0), "1");
    EXPECT_EQ(share_text(0.25), "1/4");
    EXPECT_EQ(share_text(1.0 / 64), "1/64");
    EXPECT_EQ(share_text(0.3), "0.3");
}

// The projection: a world unit at depth z spans height / (2 z tan(fov/2)) pixels. A unit sphere at
// distance 5 on the view axis with a 90 degree field of view is nearest at depth 4; an error of 0.01 at
// scale 2 on a 400-pixel image is 0.02 * 400 / 8 = 1 pixel.
TEST(AutoDetail, ErrorInPixelsAtTheNearestDepth) {
    Object o;
    o.scale = {2, 0.5, 1};
    o.translate = {0, 0, -5};
    Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.fov_y = 90;
    const BoundingSphere unit{{0, 0, 0}, 0.5};  // times the scale 2: radius 1
    EXPECT_NEAR(error_px(0.01, unit, o, c, 400), 1.0, 1e-12);
    EXPECT_EQ(error_px(0.0, unit, o, c, 400), 0.0);
    // Inside the bounds: full detail, whatever the error.
    c.eye = {0, 0, -4.5};
    EXPECT_TRUE(std::isinf(error_px(1e-9, unit, o, c, 400)));
    // A sphere reaching past the near plane is measured there.
    c.eye = {0, 0, -3.5};
    c.target = {0, 0, -4};
    o.translate = {0, 0, -5};
    c.near = 0.1;
    EXPECT_NEAR(error_px(0.01, unit, o, c, 400), 0.02 * 400 / (2 * 0.5), 1e-9);
}

TEST(AutoDetail, TheCoarsestLevelWithinTheBound) {
    LodChain chain;
    const auto level = [](double share, size_t triangles, double error) {
        LodLevel l;
        l.share = share;
        l.mesh.indices.resize(3 * triangles);
        l.error = error;
        return l;
    };
    chain.levels = {level(1, 1000, 0), level(0.5, 500, 0.001), level(0.25, 250, 0.004), level(0.125, 125, 0.003)};
    Object o;
    o.translate = {0, 0, -5};
    Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.fov_y = 90;
    const BoundingSphere unit{{0, 0, 0}, 1};
    // At 400 pixels and depth 4 an object unit is 50 pixels: errors 0.05, 0.2 and 0.15 pixels.
    EXPECT_EQ(auto_detail_level(chain, unit, o, c, 400, 0.5), 3u);   // the fewest triangles within 0.5
    EXPECT_EQ(auto_detail_level(chain, unit, o, c, 400, 0.16), 3u);  // 1/4 is out, 1/8 (a lower error) in
    EXPECT_EQ(auto_detail_level(chain, unit, o, c, 400, 0.1), 1u);
    EXPECT_EQ(auto_detail_level(chain, unit, o, c, 400, 0.01), 0u);  // only the mesh as authored
    c.eye = {0, 0, -5};  // inside
    EXPECT_EQ(auto_detail_level(chain, unit, o, c, 400, 1e6), 0u);
}

} // namespace
} // namespace shadelab
