// Back-face culling on the CPU (mesh/back_faces.h) against an independent test: the winding of each
// triangle projected to the screen, as a rasteriser sees it.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "mesh/back_faces.h"
#include "mesh/primitives.h"

namespace shadelab {
namespace {

struct Kept {
    std::vector<uint32_t> indices, triangles;
};

Kept keep(const Mesh& mesh, const glm::vec3& eye) {
    const FacePlanes faces = face_planes(mesh.positions, mesh.indices);
    Kept k;
    k.indices.resize(mesh.indices.size());
    k.triangles.resize(mesh.triangle_count());
    const uint32_t n = keep_front_faces(faces, mesh.indices.data(), eye, k.indices.data(), k.triangles.data());
    k.indices.resize(3 * size_t(n));
    k.triangles.resize(n);
    return k;
}

// Twice the signed area of each triangle in normalised device coordinates (y up, so counter-clockwise
// is positive), through glm's own look-at and perspective, in double. NaN where a vertex is not in
// front of the eye, whose projection has no winding.
std::vector<double> screen_areas(const Mesh& mesh, const glm::dmat4& model, const glm::dvec3& eye) {
    const glm::dmat4 vp = glm::perspective(glm::radians(45.0), 4.0 / 3.0, 0.01, 100.0) *
                          glm::lookAt(eye, glm::dvec3(0.1, -0.2, 0.05), glm::dvec3(0, 1, 0));
    std::vector<double> out;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        glm::dvec2 s[3];
        bool in_front = true;
        for (int i = 0; i < 3; ++i) {
            const glm::dvec4 c = vp * model * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[3 * t + i]]), 1.0);
            in_front = in_front && c.w > 0;
            s[i] = glm::dvec2(c) / c.w;
        }
        const glm::dvec2 u = s[1] - s[0], v = s[2] - s[0];
        out.push_back(in_front ? u.x * v.y - u.y * v.x : NAN);
    }
    return out;
}

TEST(BackFaces, CubeSeenHeadOnKeepsItsFrontFaceOnly) {
    // From +z, the unit cube's +z face is the only one facing the eye; the four side faces are seen
    // from inside their planes (the eye is at x = y = 0, inside |x| < 1), so they face away too.
    const Mesh cube = make_cube();
    const Kept k = keep(cube, {0, 0, 10});
    ASSERT_EQ(k.triangles.size(), 2u);
    for (uint32_t t : k.triangles)
        for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(cube.positions[cube.indices[3 * t + i]].z, 1.0f) << "triangle " << t;
    // The indices kept are the kept triangles' own, in order.
    for (size_t j = 0; j < k.triangles.size(); ++j)
        for (int i = 0; i < 3; ++i) EXPECT_EQ(k.indices[3 * j + i], cube.indices[3 * k.triangles[j] + i]);
}

// Every triangle the screen shows front-facing is kept, and every one dropped is back-facing on screen.
void expect_agrees_with_the_screen(const Mesh& mesh, const glm::dmat4& model, const glm::dvec3& eye, bool mirrored,
                                   double min_dropped) {
    const glm::dvec3 eye_object = glm::dvec3(glm::inverse(model) * glm::dvec4(eye, 1.0));
    const Kept k = keep(mesh, glm::vec3(eye_object));
    const std::vector<double> area = screen_areas(mesh, model, eye);
    std::vector<bool> kept(mesh.triangle_count(), false);
    for (uint32_t t : k.triangles) kept[t] = true;
    // A mirror turns the winding on screen round; the pipeline's front face turns with it.
    const double front = mirrored ? -1.0 : 1.0;
    size_t dropped = 0;
    for (size_t t = 0; t < area.size(); ++t) {
        if (std::isnan(area[t])) continue;
        if (front * area[t] > 0) {
            EXPECT_TRUE(kept[t]) << "front-facing triangle " << t << " dropped, area " << area[t];
        }
        if (!kept[t]) {
            ++dropped;
            EXPECT_LT(front * area[t], 0) << "triangle " << t;
        }
    }
    // And it does drop most of the back faces: about half of a closed surface, less the margin.
    EXPECT_GT(double(dropped), min_dropped * double(mesh.triangle_count()));
}

TEST(BackFaces, SphereAgreesWithTheScreenFromEveryDirection) {
    const Mesh sphere = make_sphere(64, 32);
    for (const glm::dvec3 eye : {glm::dvec3(0, 0, 3), glm::dvec3(2.5, 1.5, -1), glm::dvec3(-0.3, 4, 0.2), glm::dvec3(1.2, -0.9, 1.1)}) {
        SCOPED_TRACE(eye.x);
        expect_agrees_with_the_screen(sphere, glm::dmat4(1.0), eye, false, 0.35);
    }
}

TEST(BackFaces, TransformedTorusAgreesWithTheScreen) {
    // Non-uniform scale, rotation and translation: the planes are tested in object space, so the eye
    // goes there, and the test must still agree with the winding of the transformed triangles.
    const Mesh torus = make_torus(1.0, 0.35, 48, 24);
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, 0.1, -0.3));
    model = glm::rotate(model, glm::radians(35.0), glm::normalize(glm::dvec3(1, 0.4, 0.2)));
    model = glm::scale(model, glm::dvec3(1.6, 0.7, 1.1));
    expect_agrees_with_the_screen(torus, model, {0.5, 2.0, 3.5}, false, 0.25);
}

TEST(BackFaces, MirroredModelKeepsWhatThePipelineShows) {
    const Mesh torus = make_torus(1.0, 0.35, 48, 24);
    const glm::dmat4 model = glm::rotate(glm::scale(glm::dmat4(1.0), glm::dvec3(-1, 1, 1)), glm::radians(50.0), glm::dvec3(1, 0, 0));
    ASSERT_LT(glm::determinant(glm::dmat3(model)), 0);
    expect_agrees_with_the_screen(torus, model, {1, 1, 3}, true, 0.25);
}

TEST(BackFaces, ZeroAreaAndEdgeOnTrianglesAreLeftToTheRasteriser) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.indices = {0, 1, 2,   // zero area: three points on a line
                 0, 1, 3,   // in the z = 0 plane, facing +z; the eye below is in that plane: edge-on
                 0, 4, 1};  // in the y = 0 plane, facing +y; the eye is 5 units on its front side
    const Kept k = keep(m, {0.5, 5, 0});
    EXPECT_EQ(k.triangles, (std::vector<uint32_t>{0, 1, 2}));
    const Kept below = keep(m, {0.5, -5, 0});  // now behind the third
    EXPECT_EQ(below.triangles, (std::vector<uint32_t>{0, 1}));
}

TEST(BackFaces, TriangleNumbersAreOptional) {
    // The renderer asks for the numbers only when it writes primitive IDs; the indices are the same.
    const Mesh sphere = make_sphere(32, 16);
    const Kept with = keep(sphere, {0.4f, 0.3f, 3.0f});
    const FacePlanes faces = face_planes(sphere.positions, sphere.indices);
    std::vector<uint32_t> out(sphere.indices.size());
    const uint32_t n = keep_front_faces(faces, sphere.indices.data(), {0.4f, 0.3f, 3.0f}, out.data(), nullptr);
    ASSERT_EQ(n, with.triangles.size());
    out.resize(3 * size_t(n));
    EXPECT_EQ(out, with.indices);
}

TEST(BackFaces, BlocksOfEightKeepWhatEachTriangleAloneWould) {
    // keep_front_faces tests eight triangles at a time and skips or copies a block whole where it can.
    // Against the definition, triangle by triangle in double: a sphere's triangles in a random order,
    // so that most blocks are mixed, and 2,050 of them, so that the last two fall outside a block.
    Mesh sphere = make_sphere(41, 26);
    const size_t triangles = sphere.triangle_count();
    ASSERT_EQ(triangles % 8, 2u);
    std::vector<uint32_t> order(triangles);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    std::vector<uint32_t> shuffled;
    for (uint32_t t : order) shuffled.insert(shuffled.end(), &sphere.indices[3 * t], &sphere.indices[3 * t] + 3);
    sphere.indices = shuffled;
    const FacePlanes faces = face_planes(sphere.positions, sphere.indices);
    for (const glm::vec3 eye : {glm::vec3(0.3f, -0.2f, 2.5f), glm::vec3(-4, 1, 0.5f), glm::vec3(0, 0, 0)}) {
        SCOPED_TRACE(eye.x);
        const Kept k = keep(sphere, eye);
        const double margin = double(kEdgeOnMargin) * (glm::length(glm::dvec3(eye - faces.center)) + double(faces.radius));
        std::vector<uint32_t> expected;
        size_t mixed_blocks = 0, in_block = 0;
        for (size_t t = 0; t < triangles; ++t) {
            const glm::dvec4 plane(faces.plane(t));
            const double distance = glm::dot(glm::dvec3(plane), glm::dvec3(eye)) + plane.w;
            ASSERT_GT(std::abs(distance + margin), 1e-5) << "triangle " << t << " is too close to the threshold to tell";
            if (distance > -margin) expected.push_back(uint32_t(t));
            in_block += distance > -margin;
            if (t % 8 == 7) {
                mixed_blocks += in_block != 0 && in_block != 8;
                in_block = 0;
            }
        }
        EXPECT_EQ(k.triangles, expected);
        ASSERT_EQ(k.indices.size(), 3 * expected.size());
        for (size_t j = 0; j < expected.size(); ++j)
            for (int i = 0; i < 3; ++i) ASSERT_EQ(k.indices[3 * j + i], sphere.indices[3 * expected[j] + i]);
        // From inside (the centre), every plane faces away by the radius: nothing is kept.
        if (eye == glm::vec3(0, 0, 0)) EXPECT_TRUE(expected.empty());
        else EXPECT_GT(mixed_blocks, triangles / 8 / 2);  // the random order mixes most blocks
    }
}

TEST(BackFaces, EmptyMeshKeepsNothing) {
    const Mesh empty;
    EXPECT_TRUE(keep(empty, {0, 0, 1}).triangles.empty());
}

} // namespace
} // namespace shadelab
