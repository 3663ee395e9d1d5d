// Primitives against their analytic surfaces: counts as formulas of the parameters, positions on the
// surface, normals equal to the analytic normal, and winding that faces the way the normals do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <tuple>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mesh/normals.h"
#include "mesh/primitives.h"
#include "render/prepare.h"
#include "render/scene_bounds.h"
#include "util/error.h"

namespace shadelab {
namespace {

using Field = std::function<glm::dvec3(const glm::dvec3&)>;  // analytic normal at a surface point
using Surface = std::function<double(const glm::dvec3&)>;    // distance-like residual, 0 on the surface

// Every check that holds for all primitives. Positions are floats, so "on the surface" and "equal to the
// analytic normal" allow float rounding (1e-6); unit length likewise.
void check_mesh(const Mesh& mesh, const Field& analytic_normal, const Surface& residual) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::dvec3 p = mesh.positions[v], n = mesh.normals[v];
        EXPECT_NEAR(glm::length(n), 1.0, 1e-6) << "vertex " << v;
        EXPECT_NEAR(residual(p), 0.0, 1e-6) << "vertex " << v << " off the surface";
        const glm::dvec3 expected = analytic_normal(p);
        EXPECT_LT(glm::length(n - expected), 1e-5) << "vertex " << v;
    }
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const uint32_t* i = &mesh.indices[3 * t];
        const glm::vec3 fn = face_normal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
        ASSERT_NEAR(glm::length(fn), 1.0f, 1e-5f) << "triangle " << t << " is degenerate";
        for (int k = 0; k < 3; ++k) {
            EXPECT_GT(glm::dot(fn, mesh.normals[i[k]]), 0.0f) << "triangle " << t << " winds against its normals";
        }
    }
}

// A closed, consistently wound surface: with positions welded, every directed edge appears once and its
// reverse once. This also proves seam and pole copies sit at bit-identical positions.
void check_closed(const Mesh& mesh) {
    std::map<std::tuple<float, float, float>, int> id_of;
    std::vector<int> id;
    for (const glm::vec3& p : mesh.positions) {
        id.push_back(id_of.emplace(std::tuple{p.x, p.y, p.z}, static_cast<int>(id_of.size())).first->second);
    }
    std::map<std::pair<int, int>, int> directed;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
            ++directed[{id[mesh.indices[3 * t + k]], id[mesh.indices[3 * t + (k + 1) % 3]]}];
        }
    }
    for (const auto& [edge, count] : directed) {
        EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice the same way";
        EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge with no opposite: a hole";
    }
}

// Signed volume by the divergence theorem: positive only if the triangles face outwards.
double volume(const Mesh& mesh) {
    double v = 0;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                         c = mesh.positions[mesh.indices[3 * t + 2]];
        v += glm::dot(a, glm::cross(b, c)) / 6;
    }
    return v;
}

const Field kRadial = [](const glm::dvec3& p) { return glm::normalize(p); };
const Surface kUnitSphere = [](const glm::dvec3& p) { return glm::length(p) - 1; };

TEST(Sphere, CountsFollowTheParameters) {
    for (auto [segments, rings] : {std::pair{3, 2}, {4, 3}, {32, 16}, {7, 5}}) {
        const Mesh mesh = make_sphere(segments, rings);
        // Two poles plus rings - 1 interior rings of segments + 1 (the seam doubled); one cap triangle per
        // segment at each pole and two per cell of the rings - 2 interior bands.
        EXPECT_EQ(mesh.positions.size(), size_t(2 + (rings - 1) * (segments + 1))) << segments << "x" << rings;
        EXPECT_EQ(mesh.triangle_count(), size_t(2 * segments + 2 * segments * (rings - 2))) << segments << "x" << rings;
    }
}

TEST(Sphere, OnTheUnitSphereWithRadialNormalsAndOutwardWinding) {
    for (auto [segments, rings] : {std::pair{3, 2}, {4, 3}, {32, 16}, {7, 5}}) {
        SCOPED_TRACE(std::to_string(segments) + "x" + std::to_string(rings));
        const Mesh mesh = make_sphere(segments, rings);
        check_mesh(mesh, kRadial, kUnitSphere);
        check_closed(mesh);
        EXPECT_GT(volume(mesh), 0.0);
    }
}

TEST(Sphere, PolesOnYAndFineVolumeNearAnalytic) {
    const Mesh mesh = make_sphere(128, 64);
    int poles = 0;
    for (const glm::vec3& p : mesh.positions) poles += (p == glm::vec3(0, 1, 0)) + (p == glm::vec3(0, -1, 0));
    EXPECT_EQ(poles, 2);
    // An inscribed polyhedron has a little less volume than the ball: within 0.2% at 128 x 64.
    EXPECT_NEAR(volume(mesh), 4 * std::numbers::pi / 3, 4 * std::numbers::pi / 3 * 2e-3);
    EXPECT_LT(volume(mesh), 4 * std::numbers::pi / 3);
}

TEST(Icosphere, CountsFollowTheSubdivisions) {
    for (int k = 0; k <= 4; ++k) {
        const Mesh mesh = make_icosphere(k);
        // Each level splits every face into 4 and adds one shared vertex per edge: V = 10 * 4^k + 2.
        const size_t faces = 20 * (size_t(1) << (2 * k));
        EXPECT_EQ(mesh.triangle_count(), faces) << k;
        EXPECT_EQ(mesh.positions.size(), 10 * (size_t(1) << (2 * k)) + 2) << k;
    }
}

TEST(Icosphere, WeldedOnTheUnitSphereWithNormalsEqualToPositions) {
    for (int k = 0; k <= 3; ++k) {
        SCOPED_TRACE("subdivisions " + std::to_string(k));
        const Mesh mesh = make_icosphere(k);
        check_mesh(mesh, kRadial, kUnitSphere);
        check_closed(mesh);
        for (size_t v = 0; v < mesh.positions.size(); ++v) EXPECT_EQ(mesh.normals[v], mesh.positions[v]);
        // Welded: no two vertices at the same place.
        std::map<std::tuple<float, float, float>, int> seen;
        for (const glm::vec3& p : mesh.positions) {
            const int count = ++seen[std::tuple{p.x, p.y, p.z}];
            EXPECT_EQ(count, 1);
        }
    }
}

TEST(Icosphere, IcosahedronEdgesAllEqual) {
    // The 30 edges of a regular icosahedron of circumradius 1 have length 4 / sqrt(10 + 2 sqrt 5).
    const Mesh mesh = make_icosphere(0);
    const double edge = 4 / std::sqrt(10 + 2 * std::sqrt(5.0));
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a = mesh.positions[mesh.indices[3 * t + k]];
            const glm::dvec3 b = mesh.positions[mesh.indices[3 * t + (k + 1) % 3]];
            EXPECT_NEAR(glm::length(a - b), edge, 1e-6);
        }
    }
}

TEST(Torus, CountsFollowTheParameters) {
    for (auto [segments, rings] : {std::pair{3, 3}, {48, 24}, {5, 7}}) {
        const Mesh mesh = make_torus(1.0, 0.4, segments, rings);
        EXPECT_EQ(mesh.positions.size(), size_t((segments + 1) * (rings + 1)));  // both seams doubled
        EXPECT_EQ(mesh.triangle_count(), size_t(2 * segments * rings));
    }
}

TEST(Torus, OnTheSurfaceWithAnalyticNormals) {
    struct Case {
        double big, small;  // major and minor radius
        int segments, rings;
    };
    for (const Case& c : {Case{1.0, 0.4, 48, 24}, Case{2.0, 0.5, 3, 3}, Case{1.0, 0.9, 5, 7}}) {
        SCOPED_TRACE("torus " + std::to_string(c.big) + " " + std::to_string(c.small) + " " +
                     std::to_string(c.segments) + "x" + std::to_string(c.rings));
        // The tube centre nearest p is major * (p.x, 0, p.z) / |(p.x, 0, p.z)|; the normal points away from it.
        const double big = c.big, small = c.small;
        const auto centre = [big](const glm::dvec3& p) { return big * glm::normalize(glm::dvec3(p.x, 0, p.z)); };
        const Field normal = [centre](const glm::dvec3& p) { return glm::normalize(p - centre(p)); };
        const Surface residual = [big, small](const glm::dvec3& p) {
            return std::hypot(std::hypot(p.x, p.z) - big, p.y) - small;
        };
        const Mesh mesh = make_torus(c.big, c.small, c.segments, c.rings);
        check_mesh(mesh, normal, residual);
        check_closed(mesh);
        EXPECT_GT(volume(mesh), 0.0);
    }
}

TEST(Torus, FineVolumeNearAnalytic) {
    // 2 pi^2 R r^2; the inscribed mesh is within 0.5% at 96 x 48.
    const Mesh mesh = make_torus(1.0, 0.4, 96, 48);
    const double expected = 2 * std::numbers::pi * std::numbers::pi * 1.0 * 0.4 * 0.4;
    EXPECT_NEAR(volume(mesh), expected, expected * 5e-3);
}

TEST(Cube, TwentyFourVerticesTwelveTrianglesFaceNormals) {
    const Mesh mesh = make_cube();
    EXPECT_EQ(mesh.positions.size(), 24u);
    EXPECT_EQ(mesh.triangle_count(), 12u);
    // On the surface of [-1,1]^3 at a corner: every coordinate is +-1. The normal is the axis of one of
    // them, with its sign.
    for (size_t v = 0; v < 24; ++v) {
        const glm::vec3 p = mesh.positions[v], n = mesh.normals[v];
        for (int i = 0; i < 3; ++i) EXPECT_EQ(std::fabs(p[i]), 1.0f);
        int axes = 0;
        for (int i = 0; i < 3; ++i) {
            if (n[i] != 0) {
                ++axes;
                EXPECT_EQ(n[i], p[i]) << "normal must point out through its face";
            }
        }
        EXPECT_EQ(axes, 1);
    }
    for (size_t t = 0; t < 12; ++t) {
        const uint32_t* i = &mesh.indices[3 * t];
        const glm::vec3 fn = face_normal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.normals[i[k]], fn) << "triangle " << t;
    }
    // Six faces, two triangles each.
    std::map<std::tuple<float, float, float>, int> per_normal;
    for (size_t t = 0; t < 12; ++t) {
        const glm::vec3 n = mesh.normals[mesh.indices[3 * t]];
        ++per_normal[{n.x, n.y, n.z}];
    }
    EXPECT_EQ(per_normal.size(), 6u);
    for (const auto& [n, count] : per_normal) EXPECT_EQ(count, 2);
    check_closed(mesh);
    EXPECT_NEAR(volume(mesh), 8.0, 1e-9);
}

TEST(Cube, PassesTheGenericChecks) {
    const Mesh mesh = make_cube();
    // The analytic normal differs per face, so check_mesh is run face by face. A triangle's face is the
    // axis on which its three corners agree, and the normal is that axis with the corners' sign.
    int faces_found = 0;
    for (size_t t = 0; t < 12; ++t) {
        Mesh one;
        for (int k = 0; k < 3; ++k) {
            one.positions.push_back(mesh.positions[mesh.indices[3 * t + k]]);
            one.normals.push_back(mesh.normals[mesh.indices[3 * t + k]]);
            one.indices.push_back(static_cast<uint32_t>(k));
        }
        glm::dvec3 n(0);
        for (int i = 0; i < 3; ++i) {
            if (one.positions[0][i] == one.positions[1][i] && one.positions[1][i] == one.positions[2][i]) {
                n[i] = one.positions[0][i];
                ++faces_found;
            }
        }
        check_mesh(one, [n](const glm::dvec3&) { return n; },
                   [n](const glm::dvec3& p) { return glm::dot(p, n) - 1; });  // on the face's plane
    }
    EXPECT_EQ(faces_found, 12);  // exactly one shared axis per triangle
}

TEST(Plane, CountsFollowTheSubdivisions) {
    for (int n : {1, 2, 7, 64}) {
        const Mesh mesh = make_plane(n);
        EXPECT_EQ(mesh.positions.size(), size_t((n + 1) * (n + 1)));
        EXPECT_EQ(mesh.triangle_count(), size_t(2 * n * n));
    }
}

TEST(Plane, SquareInXZFacingUp) {
    for (int n : {1, 2, 7}) {
        SCOPED_TRACE("subdivisions " + std::to_string(n));
        const Mesh mesh = make_plane(n);
        check_mesh(mesh, [](const glm::dvec3&) { return glm::dvec3(0, 1, 0); },
                   [](const glm::dvec3& p) { return p.y; });
        double area = 0;
        glm::vec3 lo(2), hi(-2);
        for (const glm::vec3& p : mesh.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        EXPECT_EQ(lo, glm::vec3(-1, 0, -1));
        EXPECT_EQ(hi, glm::vec3(1, 0, 1));
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                             c = mesh.positions[mesh.indices[3 * t + 2]];
            const glm::dvec3 cross = glm::cross(b - a, c - a);
            EXPECT_GT(cross.y, 0.0) << "counter-clockwise seen from +Y";
            area += cross.y / 2;
        }
        EXPECT_NEAR(area, 4.0, 1e-9);  // the triangles tile the square without overlap
    }
}

TEST(Primitives, OutOfRangeParametersThrowInputError) {
    EXPECT_THROW(make_sphere(2, 8), InputError);
    EXPECT_THROW(make_sphere(8, 1), InputError);
    EXPECT_THROW(make_sphere(-5, -5), InputError);
    EXPECT_THROW(make_sphere(100000, 100000), InputError);  // too many vertices
    EXPECT_THROW(make_icosphere(-1), InputError);
    EXPECT_THROW(make_icosphere(11), InputError);
    EXPECT_THROW(make_torus(1, 0.4, 2, 8), InputError);
    EXPECT_THROW(make_torus(1, 0.4, 8, 2), InputError);
    EXPECT_THROW(make_torus(1, 0, 8, 8), InputError);
    EXPECT_THROW(make_torus(1, -0.4, 8, 8), InputError);
    EXPECT_THROW(make_torus(0.4, 0.4, 8, 8), InputError);  // no hole: the inner side collapses
    EXPECT_THROW(make_torus(NAN, 0.4, 8, 8), InputError);
    EXPECT_THROW(make_torus(INFINITY, 0.4, 8, 8), InputError);
    EXPECT_THROW(make_plane(0), InputError);
    try {
        make_sphere(2, 8);
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("segments"), std::string::npos) << e.what();
    }
}

// A scene's meshes are held to a limit in all, checked as they are built: three default spheres (2017
// vertices each) under a limit of 5000 stop at the third, named with the scene's file. (The limit is
// kMaxMeshVertices; a file of 300,000 empty objects once grew to 13 GB.)
TEST(PreparedScene, MeshesInAllAreHeldToTheVertexLimit) {
    Scene scene;
    scene.objects.resize(3);
    for (Object& o : scene.objects) o.mesh.segments = 64, o.mesh.rings = 32;  // the scene reader's default sphere
    PrepareOptions options;
    options.source = "many.json";
    options.max_vertices = 5000;
    try {
        prepare_scene(scene, options);
        ADD_FAILURE() << "prepared";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "many.json: objects[2]: the scene's meshes pass 5000 vertices in all here (a scene may hold as many as one mesh may)");
    }
    options.max_vertices = 3 * 2017;
    EXPECT_EQ(prepare_scene(scene, options).objects.size(), 3u);
    EXPECT_EQ(PrepareOptions{}.max_vertices, kMaxMeshVertices);
    // Normals split vertices at creases: a sphere of 16 x 8 (121 vertices) with a crease angle of 0
    // gives every face its own corners. The meshes as drawn are held to the limit too.
    Scene creased;
    creased.objects.resize(1);
    creased.objects[0].mesh.segments = 16, creased.objects[0].mesh.rings = 8;
    creased.objects[0].normals = NormalMode::Angle;
    creased.objects[0].crease_angle = 0;
    options.max_vertices = 400;
    const size_t split = prepare_scene(creased, PrepareOptions{}).objects[0].mesh.positions.size();
    EXPECT_GT(split, 400u);  // 480
    EXPECT_THROW(prepare_scene(creased, options), InputError);
    options.max_vertices = double(split);
    EXPECT_EQ(prepare_scene(creased, options).objects.size(), 1u);
}

// What a scene is counted by before any mesh is built must be what the builders build.
TEST(Primitives, VertexCountsAreKnownBeforeBuilding) {
    for (int segments : {3, 4, 17, 64})
        for (int rings : {2, 3, 16, 33}) EXPECT_EQ(double(make_sphere(segments, rings).positions.size()), sphere_vertex_count(segments, rings));
    for (int s = 0; s <= 5; ++s) EXPECT_EQ(double(make_icosphere(s).positions.size()), icosphere_vertex_count(s)) << s;
    for (int segments : {3, 5, 48})
        for (int rings : {3, 7, 24}) EXPECT_EQ(double(make_torus(1, 0.4, segments, rings).positions.size()), torus_vertex_count(segments, rings));
    EXPECT_EQ(double(make_cube().positions.size()), cube_vertex_count());
    for (int s : {1, 2, 8, 31}) EXPECT_EQ(double(make_plane(s).positions.size()), plane_vertex_count(s)) << s;
}

// A file of 300,000 default spheres (600M vertices) is refused at the object where the count passes
// the limit, before any mesh is built: in a child whose address space is held to 512 MiB more than it
// has, which building the first 16,635 spheres (2^25 vertices) would pass several times over.
TEST(PreparedScene, ASceneIsCountedBeforeItsMeshesAreBuilt) {
    Scene scene;
    scene.objects.resize(300000);
    for (Object& o : scene.objects) o.mesh.segments = 64, o.mesh.rings = 32;  // the scene reader's default sphere
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::ifstream status("/proc/self/status");
        std::string line;
        rlim_t size = 0;
        while (std::getline(status, line))
            if (line.rfind("VmSize:", 0) == 0) size = rlim_t(std::strtoull(line.c_str() + 7, nullptr, 10)) << 10;
        const rlimit limit{size + (rlim_t(512) << 20), size + (rlim_t(512) << 20)};
        ::setrlimit(RLIMIT_AS, &limit);
        PrepareOptions options;
        options.source = "many.json";
        try {
            prepare_scene(scene, options);
        } catch (const InputError& e) {
            ::_exit(std::string(e.what()).rfind("many.json: objects[16635]: the scene's meshes pass 33554432 vertices in all", 0) == 0 ? 0 : 2);
        } catch (const std::bad_alloc&) {
            ::_exit(3);
        }
        ::_exit(4);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "2: another message, 3: out of memory (meshes built before the count), 4: no error";
}

// Each object's bounding radius in world space is held to 1e-6 .. 1e6 (the scene reader's bounds on
// lengths), with its place: a mesh 1e-20 across is refused at the largest scale, and one 1e-9 across
// is accepted at scale 1e6 and refused at 1.
TEST(PreparedScene, AnObjectsSizeInWorldSpaceIsBounded) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("shadelab-radius-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "nano.obj") << "v 0 0 0\nv 2e-9 0 0\nv 0 2e-9 0\nf 1 2 3\n";
    Scene scene;
    scene.objects.resize(2);
    scene.objects[1].mesh.primitive = Primitive::File;
    scene.objects[1].mesh.file = dir / "nano.obj";
    PrepareOptions options;
    options.source = "nano.json";
    try {
        prepare_scene(scene, options);
        ADD_FAILURE() << "prepared";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "nano.json: objects[1]: its bounding sphere in world space has radius 1.41421e-09, outside 1e-6 to 1e6 "
                               "(its mesh's size times its scale)");
    }
    scene.objects[1].scale = glm::dvec3(1e6);
    const PreparedScene ok = prepare_scene(scene, options);
    EXPECT_NEAR(world_radius(ok.objects[1].mesh, ok.objects[1].model), 1.41421e-3, 1e-8);
    scene.objects[0].scale = glm::dvec3(2e5, 1, 1);  // a unit sphere stretched to 2e5 x 1 x 1: within
    scene.objects[0].translate = glm::dvec3(1e6, 0, 0);  // far out, which the radius does not count
    EXPECT_EQ(prepare_scene(scene, options).objects.size(), 2u);
    scene.objects[0].scale = glm::dvec3(2e6, 1, 1);
    EXPECT_THROW(prepare_scene(scene, options), InputError);
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace shadelab
