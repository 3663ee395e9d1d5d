// Face normals from winding, and averaged vertex normals against analytic ones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mesh/normals.h"
#include "mesh/primitives.h"

namespace shadelab {
namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void expect_near(const glm::vec3& got, const glm::dvec3& want, double tolerance = 1e-6) {
    EXPECT_LT(glm::length(glm::dvec3(got) - want), tolerance)
        << "got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", " << want.y << ", "
        << want.z << ")";
}

// Largest angle in degrees between each vertex normal and the unit vector `expected` gives for it.
template <class Expected>
double max_angle_error_deg(const Mesh& mesh, Expected expected) {
    double worst = 0;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const double c = glm::dot(glm::normalize(glm::dvec3(mesh.normals[v])), expected(v));
        worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / std::numbers::pi);
    }
    return worst;
}

// The unit sphere's normal is its position.
double sphere_error_deg(const Mesh& mesh) {
    return max_angle_error_deg(mesh, [&](size_t v) { return glm::normalize(glm::dvec3(mesh.positions[v])); });
}

TEST(FaceNormal, FollowsCounterClockwiseWinding) {
    expect_near(face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {0, 0, 1});
    expect_near(face_normal({0, 0, 0}, {0, 1, 0}, {1, 0, 0}), {0, 0, -1});
    // The triangle cutting the positive octant faces away from the origin.
    const glm::dvec3 diagonal = glm::dvec3(1, 1, 1) / std::sqrt(3.0);
    expect_near(face_normal({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), diagonal);
    expect_near(face_normal({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), -diagonal);
    // Rotating the corners keeps the facing.
    expect_near(face_normal({0, 1, 0}, {0, 0, 1}, {1, 0, 0}), diagonal);
}

TEST(FaceNormal, IsUnitAndScaleFree) {
    // A tiny but well-shaped triangle is not degenerate: the test is relative to its own size.
    expect_near(face_normal({0, 0, 0}, {1e-20f, 0, 0}, {0, 1e-20f, 0}), {0, 0, 1});
    expect_near(face_normal({0, 0, 0}, {1e20f, 0, 0}, {0, 0, -1e20f}), {0, 1, 0});
    const glm::vec3 n = face_normal({0.3f, -2, 5}, {1.7f, 0.2f, 4}, {-1, 3, 2.5f});
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

TEST(FaceNormal, DegenerateTrianglesGiveZero) {
    const glm::vec3 zero(0);
    EXPECT_EQ(face_normal({1, 2, 3}, {1, 2, 3}, {1, 2, 3}), zero);   // one point
    EXPECT_EQ(face_normal({0, 0, 0}, {1, 0, 0}, {1, 0, 0}), zero);   // a repeated vertex
    EXPECT_EQ(face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), zero);   // collinear, exactly
    // Collinear up to float rounding: |cross| is 2.5e-8 of the longest edge squared, and its direction noise.
    EXPECT_EQ(face_normal({0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}, {0.7f, 0.8f, 0.9f}), zero);
    EXPECT_EQ(face_normal({0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}), zero);
    EXPECT_EQ(face_normal({0, 0, 0}, {INFINITY, 0, 0}, {0, 1, 0}), zero);
}

TEST(VertexNormals, AngleWeightedMatchesTheFineSphere) {
    Mesh mesh = make_sphere(128, 64);
    mesh.normals.assign(mesh.positions.size(), glm::vec3(1, 0, 0));  // replaced, not blended
    compute_vertex_normals(mesh, NormalMode::Angle, 180);
    ASSERT_EQ(mesh.positions.size(), size_t(2 + 63 * 129));  // no vertex added at crease 180
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    // Cells are 2.8 degrees; the angle-weighted average is within 0.1 degree of the true normal.
    EXPECT_LT(sphere_error_deg(mesh), 0.1);
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

TEST(VertexNormals, AreaAndUniformAreCloseOnTheFineSphere) {
    // These weightings are only first-order accurate on the uneven UV cells: within 1 degree at 128 x 64.
    for (NormalMode mode : {NormalMode::Area, NormalMode::Uniform}) {
        Mesh mesh = make_sphere(128, 64);
        compute_vertex_normals(mesh, mode, 180);
        EXPECT_LT(sphere_error_deg(mesh), 1.0) << static_cast<int>(mode);
    }
}

TEST(VertexNormals, SeamCopiesShareOneNormal) {
    // Column 0 and the doubled seam column sit at the same places; welded, they must agree exactly.
    Mesh mesh = make_sphere(16, 8);
    compute_vertex_normals(mesh, NormalMode::Angle, 180);
    for (int ring = 0; ring < 7; ++ring) {
        const size_t first = 1 + size_t(ring) * 17;
        EXPECT_EQ(mesh.positions[first], mesh.positions[first + 16]);
        EXPECT_EQ(mesh.normals[first], mesh.normals[first + 16]) << "ring " << ring + 1;
    }
}

TEST(VertexNormals, MinusZeroWeldsWithZero) {
    // A roof of two faces, (-1, 0, 1) / sqrt(2) and (1, 0, 1) / sqrt(2), meeting along the y axis, each
    // with its own copies of the ridge, one half written with -0: welded, the ridge's four vertices
    // share the faces' mean, (0, 0, 1); apart, each would keep its own face's.
    Mesh roof;
    roof.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 1}, {-0.0f, 0, 0}, {-1, 0, 1}, {-0.0f, 1, 0}};
    roof.indices = {0, 2, 1, 3, 5, 4};
    compute_vertex_normals(roof, NormalMode::Angle, 180);
    ASSERT_EQ(roof.positions.size(), 6u);
    for (int v : {0, 1, 3, 5}) expect_near(roof.normals[v], glm::dvec3(0, 0, 1), 1e-7);
}

TEST(VertexNormals, WeldedIcosphereAndTorus) {
    Mesh ico = make_icosphere(4);
    compute_vertex_normals(ico, NormalMode::Angle, 180);
    EXPECT_LT(sphere_error_deg(ico), 0.5);

    const Mesh exact = make_torus(1.0, 0.4, 96, 48);
    Mesh torus = exact;
    compute_vertex_normals(torus, NormalMode::Angle, 180);
    ASSERT_EQ(torus.positions.size(), exact.positions.size());
    EXPECT_LT(max_angle_error_deg(torus, [&](size_t v) { return glm::dvec3(exact.normals[v]); }), 0.5);
}

TEST(VertexNormals, GenerousCreaseLeavesASmoothMeshAlone) {
    // Neighbouring faces of a 32 x 16 sphere differ by about 11 degrees: a 45 degree crease splits nothing.
    Mesh smooth = make_sphere(32, 16), creased = smooth;
    compute_vertex_normals(smooth, NormalMode::Angle, 180);
    compute_vertex_normals(creased, NormalMode::Angle, 45);
    EXPECT_EQ(creased.positions, smooth.positions);
    EXPECT_EQ(creased.indices, smooth.indices);
    EXPECT_EQ(creased.normals, smooth.normals);
}

TEST(VertexNormals, ALargeFanInATiltedPlaneHasItsPlanesNormalBelowTheCrease) {
    // 500 triangles around one centre (the middle of a large polygon, as the OBJ reader fans it), in a
    // plane whose normal is n: every face is within any crease of every other, so every vertex normal,
    // the centre's too, is n, and no vertex is split.
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 2, 3));
    const glm::dvec3 u = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1))), w = glm::cross(n, u);
    const int k = 500;
    Mesh fan;
    fan.positions.emplace_back(0, 0, 0);
    for (int i = 0; i < k; ++i) {
        const double a = 2 * std::numbers::pi * i / k;
        fan.positions.emplace_back(glm::vec3(std::cos(a) * u + std::sin(a) * w));
    }
    for (int i = 0; i < k; ++i) fan.indices.insert(fan.indices.end(), {0u, uint32_t(1 + i), uint32_t(1 + (i + 1) % k)});
    for (double crease : {30.0, 1.0}) {
        Mesh mesh = fan;
        compute_vertex_normals(mesh, NormalMode::Angle, crease);
        ASSERT_EQ(mesh.positions.size(), fan.positions.size()) << crease;
        // The corners are floats, each up to sqrt(3) * 2^-24 from the plane, on triangles whose shortest
        // edge is 2 sin(pi / 500) = 0.0126: each face's normal is tilted by up to about 2 * 1.03e-7 /
        // 0.0126 = 1.6e-5 rad, and so is their average.
        for (const glm::vec3& normal : mesh.normals) expect_near(normal, n, 2e-5);
    }
}

TEST(VertexNormals, ACreasedConesApexAveragesTheFacesWithinTheCreaseOfEachFace) {
    // k faces around the apex (0, 0, 1) of a cone on the unit circle. Face i holds the chord at distance
    // r = cos(pi / k) from the axis, so its normal is (cos a_i, sin a_i, r) / sqrt(1 + r^2), a_i its
    // chord's azimuth, and faces d apart meet at an angle whose cosine is (cos(2 pi d / k) + r^2) /
    // (1 + r^2). A crease halfway between d = J and J + 1 lets each apex corner average exactly its face
    // and J on either side, all of the same corner angle: a normal at a_i whose height is (2J + 1) r
    // against a horizontal sum over |d| <= J of cos(2 pi d / k). Every corner's differs, so the apex
    // gets k copies. Up to 64 corners a corner tests every face at its position; above, in buckets.
    for (int k : {48, 3000}) {
        for (int J : {0, k / 12, k / 4}) {
            SCOPED_TRACE("k " + std::to_string(k) + " J " + std::to_string(J));
            Mesh cone;
            cone.positions.emplace_back(0, 0, 1);
            for (int i = 0; i < k; ++i) cone.positions.emplace_back(std::cos(2 * std::numbers::pi * i / k), std::sin(2 * std::numbers::pi * i / k), 0);
            for (int i = 0; i < k; ++i) cone.indices.insert(cone.indices.end(), {0u, uint32_t(1 + i), uint32_t(1 + (i + 1) % k)});
            const double r = std::cos(std::numbers::pi / k);
            const double crease = glm::degrees(std::acos((std::cos(2 * std::numbers::pi * (J + 0.5) / k) + r * r) / (1 + r * r)));
            compute_vertex_normals(cone, NormalMode::Angle, crease);
            // A rim vertex has two faces, d = 1 apart: a copy for each but at J = 0.
            ASSERT_EQ(cone.positions.size(), size_t(J == 0 ? 3 * k : 2 * k));
            double horizontal = 0;
            for (int d = -J; d <= J; ++d) horizontal += std::cos(2 * std::numbers::pi * d / k);
            const glm::dvec2 side = glm::normalize(glm::dvec2(horizontal, (2 * J + 1) * r));
            for (int i = 0; i < k; ++i) {
                const double a = 2 * std::numbers::pi * (i + 0.5) / k;
                // The rim is floats: each face normal tilts by up to about 2 * 6e-8 / (2 sin(pi / k)),
                // 3e-5 at k = 3000, and so does their average.
                expect_near(cone.normals[cone.indices[3 * i]], {side.x * std::cos(a), side.x * std::sin(a), side.y}, 5e-5);
            }
        }
    }
}

TEST(VertexNormals, AFoldedFanSplitsItsCentreInTwoOnly) {
    // 100 triangles around the origin in the plane z = 0 (a from 0 to pi), and 100 folded down into y = 0
    // (a from pi to 2 pi): at a crease of 45 the centre's corners count their own half, so each half's
    // share one vertex, of its plane's normal. 203 corners: the bucketed path, which must not split
    // corners that count the same faces.
    const int k = 100;
    Mesh fan;
    fan.positions.emplace_back(0, 0, 0);
    for (int i = 0; i <= 2 * k; ++i) {
        const double a = std::numbers::pi * i / k;
        fan.positions.push_back(i <= k ? glm::vec3(std::cos(a), std::sin(a), 0) : glm::vec3(std::cos(a), 0, std::sin(a)));
    }
    for (int i = 0; i < 2 * k; ++i) fan.indices.insert(fan.indices.end(), {0u, uint32_t(1 + i), uint32_t(2 + i)});
    // And three of no area there, whose centre corners have no direction of their own and so take every
    // face: each half adds pi of corner angle, so (0, -1, 1) / sqrt(2).
    for (int i = 0; i < 3; ++i) fan.indices.insert(fan.indices.end(), {0u, uint32_t(1 + 50 * i), uint32_t(1 + 50 * i)});
    compute_vertex_normals(fan, NormalMode::Angle, 45);
    for (int half = 0; half < 2; ++half) {
        const uint32_t centre = fan.indices[3 * half * k];
        for (int i = half * k; i < (half + 1) * k; ++i) EXPECT_EQ(fan.indices[3 * i], centre) << i;
        expect_near(fan.normals[centre], half == 0 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, -1, 0), 1e-7);
    }
    const uint32_t degenerate = fan.indices[3 * 2 * k];
    for (int i = 0; i < 3; ++i) EXPECT_EQ(fan.indices[3 * (2 * k + i)], degenerate);
    expect_near(fan.normals[degenerate], glm::dvec3(0, -1, 1) / std::sqrt(2.0), 1e-6);
    EXPECT_NE(fan.indices[0], fan.indices[3 * k]);
    EXPECT_NE(fan.indices[0], degenerate);
}

TEST(VertexNormals, CubeSmoothedAtCrease180PointsAlongTheDiagonals) {
    // With angle weights each of a corner's three faces adds 90 degrees, however its square is split.
    for (double crease : {180.0, 91.0}) {
        Mesh mesh = make_cube();
        compute_vertex_normals(mesh, NormalMode::Angle, crease);
        ASSERT_EQ(mesh.positions.size(), 24u) << crease;
        for (size_t v = 0; v < 24; ++v) {
            expect_near(mesh.normals[v], glm::sign(glm::dvec3(mesh.positions[v])) / std::sqrt(3.0));
        }
    }
    // Area and uniform weights depend on the diagonals, but still point into the corner's octant.
    for (NormalMode mode : {NormalMode::Area, NormalMode::Uniform}) {
        Mesh mesh = make_cube();
        compute_vertex_normals(mesh, mode, 180);
        for (size_t v = 0; v < 24; ++v) {
            EXPECT_NEAR(glm::length(mesh.normals[v]), 1.0f, 1e-6f);
            for (int i = 0; i < 3; ++i) EXPECT_GT(mesh.normals[v][i] * mesh.positions[v][i], 0.0f);
        }
    }
}

TEST(VertexNormals, CubeCreasedKeepsFaceNormals) {
    for (NormalMode mode : {NormalMode::Angle, NormalMode::Area, NormalMode::Uniform}) {
        for (double crease : {45.0, 89.0, 0.0}) {
            Mesh mesh = make_cube();
            compute_vertex_normals(mesh, mode, crease);
            ASSERT_EQ(mesh.positions.size(), 24u);
            for (size_t t = 0; t < 12; ++t) {
                const uint32_t* i = &mesh.indices[3 * t];
                const glm::vec3 fn = face_normal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
                for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.normals[i[k]], fn) << "crease " << crease;
            }
        }
    }
}

TEST(VertexNormals, CreaseSplitsAWeldedCube) {
    // 8 shared corners: a 45 degree crease must give each face its own copies, 3 per corner.
    Mesh mesh;
    for (int i = 0; i < 8; ++i) mesh.positions.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    const Mesh reference = make_cube();
    for (const glm::vec3& p : reference.positions) {
        mesh.indices.push_back(uint32_t((p.x > 0) | (p.y > 0) << 1 | (p.z > 0) << 2));
    }
    // make_cube's indices are 0..23 in vertex order, 4 per face; reuse its triangles on the welded corners.
    std::vector<uint32_t> corner_of_vertex = mesh.indices;
    mesh.indices.clear();
    for (uint32_t i : reference.indices) mesh.indices.push_back(corner_of_vertex[i]);
    const std::vector<uint32_t> before = mesh.indices;

    compute_vertex_normals(mesh, NormalMode::Angle, 45);
    EXPECT_EQ(mesh.positions.size(), 24u);
    ASSERT_EQ(mesh.indices.size(), before.size());
    for (size_t c = 0; c < before.size(); ++c) {
        EXPECT_EQ(mesh.positions[mesh.indices[c]], mesh.positions[before[c]]) << "a corner moved";
        EXPECT_EQ(mesh.normals[mesh.indices[c]], reference.normals[reference.indices[c]]);
    }
    for (size_t v = 0; v < 8; ++v) EXPECT_EQ(mesh.positions[v], glm::vec3(v & 1 ? 1 : -1, v & 2 ? 1 : -1, v & 4 ? 1 : -1));
}

TEST(VertexNormals, TwoSidedSheetFallsBackToTheFirstFace) {
    // The same three corners wound both ways: at crease 180 the normals cancel, and the documented
    // fallback is the first non-degenerate face, here +X.
    Mesh sheet;
    sheet.positions = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    sheet.indices = {0, 1, 2, 0, 2, 1};
    for (NormalMode mode : {NormalMode::Angle, NormalMode::Area, NormalMode::Uniform}) {
        Mesh mesh = sheet;
        compute_vertex_normals(mesh, mode, 180);
        ASSERT_EQ(mesh.normals.size(), 3u);
        for (const glm::vec3& n : mesh.normals) {
            EXPECT_TRUE(finite(n));
            EXPECT_EQ(n, glm::vec3(1, 0, 0));
        }
    }
    // Below 180 the two sides are 180 degrees apart, so each side gets its own vertices.
    Mesh mesh = sheet;
    compute_vertex_normals(mesh, NormalMode::Angle, 90);
    ASSERT_EQ(mesh.positions.size(), 6u);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(mesh.normals[mesh.indices[c]], glm::vec3(1, 0, 0));
    for (int c = 3; c < 6; ++c) EXPECT_EQ(mesh.normals[mesh.indices[c]], glm::vec3(-1, 0, 0));
}

TEST(VertexNormals, DegenerateTrianglesAddNothingAndNeverNaN) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0},  // a good triangle facing -Z
                      {0, 2, 0}, {5, 5, 5},             // 3: collinear with 0 and 1; 4: only in a point
                      {NAN, 0, 0}, {7, 7, 7}};          // 6 is in no triangle at all
    mesh.indices = {0, 1, 2,   // good
                    0, 1, 3,   // collinear sliver through corners 0 and 1
                    4, 4, 4,   // a point
                    5, 0, 2};  // NaN corner
    for (NormalMode mode : {NormalMode::Angle, NormalMode::Area, NormalMode::Uniform}) {
        for (double crease : {180.0, 30.0}) {
            SCOPED_TRACE("mode " + std::to_string(static_cast<int>(mode)) + " crease " + std::to_string(crease));
            Mesh m = mesh;
            compute_vertex_normals(m, mode, crease);
            ASSERT_EQ(m.normals.size(), m.positions.size());
            for (const glm::vec3& n : m.normals) {
                EXPECT_TRUE(finite(n));
                EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
            }
            // Every corner at 0, 1 or 2 sees only the good face, whichever triangle it is in.
            for (size_t c : {0, 1, 2, 3, 4, 10, 11}) EXPECT_EQ(m.normals[m.indices[c]], glm::vec3(0, 0, -1)) << c;
            // Vertices with no usable face fall back to (0,0,1).
            for (size_t v : {3, 4, 5, 6}) EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1)) << v;
            EXPECT_EQ(m.positions.size(), mesh.positions.size());
        }
    }
}

TEST(VertexNormals, DegenerateNeighboursDoNotTiltASmoothNormal) {
    // A sliver glued onto a fine sphere changes nothing: same mesh with and without it.
    Mesh plain = make_sphere(32, 16);
    Mesh with_sliver = plain;
    with_sliver.indices.insert(with_sliver.indices.end(), {5, 5, 6});
    compute_vertex_normals(plain, NormalMode::Angle, 180);
    compute_vertex_normals(with_sliver, NormalMode::Angle, 180);
    EXPECT_EQ(with_sliver.normals, plain.normals);
}

TEST(VertexNormals, MeshModeIsRejected) {
    Mesh mesh = make_cube();
    EXPECT_THROW(compute_vertex_normals(mesh, NormalMode::Mesh, 180), std::invalid_argument);
}

} // namespace
} // namespace shadelab
