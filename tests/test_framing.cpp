// An OBJ framed alone (prepare_obj): seen down -Z as it always was, except where that view would see
// little of it, edge-on or from behind; then from the axis direction that sees most of its faces.
#include <gtest/gtest.h>

#include "temp_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/prepare.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

// Where the eye is, seen from the target: a unit vector.
glm::dvec3 eye_direction(const Camera& c) {
    return glm::normalize(c.eye - c.target);
}

void expect_view(const PreparedScene& p, glm::dvec3 toward_eye, glm::dvec3 up, const char* what) {
    const Camera& c = p.scene.camera;
    const glm::dvec3 d = eye_direction(c);
    EXPECT_NEAR(glm::length(d - toward_eye), 0.0, 1e-12) << what << ": eye towards (" << d.x << ", " << d.y << ", " << d.z << ")";
    EXPECT_EQ(c.up, up) << what;
    // The light stays above and to the right of the camera, one radius each way, at the eye's depth.
    const glm::dvec3 forward = -d, right = glm::normalize(glm::cross(forward, up));
    const glm::dvec3 offset = p.scene.lights[0].position - c.eye;
    EXPECT_NEAR(glm::dot(offset, forward), 0.0, 1e-9) << what;
    EXPECT_GT(glm::dot(offset, right), 0.0) << what;
    EXPECT_NEAR(glm::dot(offset, right), glm::dot(offset, up), 1e-9) << what;
}

// A 2 x 2 square in the plane `axis` = `at`, its winding facing +axis, or -axis where `flip` is set.
std::string square(int axis, double at, bool flip) {
    const double corners[4][2] = {{1, 2}, {3, 2}, {3, 4}, {1, 4}};  // in the next two axes, counter-clockwise
    std::string text;
    for (const auto& c : corners) {
        double v[3];
        v[axis] = at;
        v[(axis + 1) % 3] = c[0];
        v[(axis + 2) % 3] = c[1];
        text += "v " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    }
    return text + (flip ? "f 4 3 2 1\n" : "f 1 2 3 4\n");
}

// A closed box centred at the origin, faces outward.
std::string box(double x, double y, double z) {
    std::string text;
    for (int i = 0; i < 8; ++i)
        text += "v " + std::to_string(i & 1 ? x / 2 : -x / 2) + " " + std::to_string(i & 2 ? y / 2 : -y / 2) + " " +
                std::to_string(i & 4 ? z / 2 : -z / 2) + "\n";
    return text + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

const glm::dvec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

TEST(Framing, ClosedModelsAreSeenDownMinusZ) {
    const char* data = std::getenv("SHADELAB_TEST_DATA");
    const fs::path dir = data ? fs::path(data) : fs::path(__FILE__).parent_path() / "data";
    expect_view(prepare_obj(dir / "icosahedron.obj"), kZ, kY, "icosahedron");
    TempDir tmp;
    expect_view(prepare_obj(tmp.write("cube.obj", box(1, 1, 1))), kZ, kY, "cube");
    // Deeper than wide: seen from +Z it shows a fifth of its side's area, which is enough.
    expect_view(prepare_obj(tmp.write("deep.obj", box(0.2, 1, 1))), kZ, kY, "box 0.2 x 1 x 1");
    const fs::path bunny = "/usr/share/glmark2/models/bunny.obj";
    if (fs::exists(bunny)) expect_view(prepare_obj(bunny), kZ, kY, "bunny");
}

// The case that rendered only background: a model in the plane x = -1.146 was framed edge-on.
TEST(Framing, PlanarModelsAreSeenFaceOnFromTheSideTheyFace) {
    TempDir tmp;
    expect_view(prepare_obj(tmp.write("x.obj", square(0, -1.146, false))), kX, kY, "plane x, facing +X");
    expect_view(prepare_obj(tmp.write("-x.obj", square(0, -1.146, true))), -kX, kY, "plane x, facing -X");
    expect_view(prepare_obj(tmp.write("y.obj", square(1, 0.5, false))), kY, -kZ, "plane y, facing +Y");
    expect_view(prepare_obj(tmp.write("-y.obj", square(1, 0.5, true))), -kY, kZ, "plane y, facing -Y");
    expect_view(prepare_obj(tmp.write("z.obj", square(2, 3, false))), kZ, kY, "plane z, facing +Z");
    // Faces seen from behind are culled: the old view drew nothing of it.
    expect_view(prepare_obj(tmp.write("-z.obj", square(2, 3, true))), -kZ, kY, "plane z, facing -Z");
    // A square facing (1, 1, 1) / sqrt 3, or its opposite, is seen equally from three directions: the first
    // of equals in the order +Z, -Z, +X, -X, +Y, -Y.
    const std::string tilted = "v 1 0 0\nv 0 1 0\nv 0 0 1\n";
    expect_view(prepare_obj(tmp.write("t.obj", tilted + "f 1 2 3\n")), kZ, kY, "triangle facing (1, 1, 1)");
    expect_view(prepare_obj(tmp.write("-t.obj", tilted + "f 3 2 1\n")), -kZ, kY, "triangle facing -(1, 1, 1)");
}

// Seen from +Z, a closed box shows its end, x * y; from +X its side, y * z. Below a tenth, the view turns.
TEST(Framing, LongModelsEndOnAreSeenFromTheSide) {
    TempDir tmp;
    expect_view(prepare_obj(tmp.write("rod.obj", box(0.09, 1, 1))), kX, kY, "box 0.09 x 1 x 1");
    expect_view(prepare_obj(tmp.write("plank.obj", box(1, 0.09, 1))), kY, -kZ, "box 1 x 0.09 x 1");
    expect_view(prepare_obj(tmp.write("edge.obj", box(0.11, 1, 1))), kZ, kY, "box 0.11 x 1 x 1");
    // Thin in both X and Y: the first of the equal sides, +X.
    expect_view(prepare_obj(tmp.write("needle.obj", box(0.05, 0.05, 1))), kX, kY, "box 0.05 x 0.05 x 1");
}

} // namespace
} // namespace shadelab
