// CPU tests for the viewer's parts: the scene writer (save reproduces the scene exactly), the orbit
// camera's math, and hot reload (change detection, and a broken shader giving a message, not a crash).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "gpu/glsl_compiler.h"
#include "scene/scene_json.h"
#include "scene/scene_write.h"
#include "view/camera.h"
#include "view/detail.h"
#include "view/heatmap.h"
#include "view/reload.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// Every field in hexadecimal floating point, so that "equal" means bit-equal and a mismatch shows where.
std::string exact(const glm::dvec3& v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "(%a,%a,%a)", v.x, v.y, v.z);
    return buf;
}
std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, " %a", v);
    return buf;
}
std::string describe(const Scene& s) {
    std::ostringstream o;
    const Camera& c = s.camera;
    o << "camera " << exact(c.eye) << exact(c.target) << exact(c.up) << exact(c.fov_y) << exact(c.near) << exact(c.far)
      << "\nbackground " << exact(s.background) << "\nshading " << to_string(s.shading) << "\n";
    for (const Light& l : s.lights)
        o << "light " << int(l.type) << exact(l.position) << exact(l.direction) << exact(l.ambient) << exact(l.diffuse)
          << exact(l.specular) << "\n";
    for (const Object& b : s.objects) {
        const MeshSpec& m = b.mesh;
        o << "object " << int(m.primitive) << " " << m.segments << " " << m.rings << " " << m.subdivisions << exact(m.major)
          << exact(m.minor) << " " << m.file << exact(b.translate) << exact(b.rotate) << exact(b.scale) << " "
          << int(b.normals) << exact(b.crease_angle) << exact(b.material.ambient) << exact(b.material.diffuse)
          << exact(b.material.specular) << exact(b.material.shininess) << "\n";
    }
    return o.str();
}

// Numbers that do not survive a short decimal form (0.1 + 0.2, 1/3, pi) and every kind of light and mesh.
Scene busy_scene() {
    Scene s;
    s.camera.eye = {0.1 + 0.2, 1.0 / 3.0, 2.718281828459045};
    s.camera.target = {-0.25, 1e-7, 3.141592653589793};
    s.camera.up = {0.0, 1.0, 1e-3};
    s.camera.fov_y = 37.123456789;
    s.camera.near = 0.0123;
    s.camera.far = 987.654321;
    s.background = {0.05, 0.1, 0.15};
    s.shading = Shading::BlinnPhong;
    Light point;
    point.position = {1.0 / 7.0, -2.5, 1e5};
    point.ambient = {0.01, 0.02, 0.03};
    point.diffuse = {2.5, 1.0, 0.0};
    Light dir;
    dir.type = LightType::Directional;
    dir.direction = {0.3, -1.0 / 3.0, -0.7};
    dir.specular = {0.0, 0.0, 0.0};
    s.lights = {point, dir};
    Object sphere;
    sphere.mesh.segments = 17;
    sphere.mesh.rings = 9;
    sphere.translate = {1e-3, -2.0, 0.5};
    sphere.rotate = {10.5, -20.25, 33.0 + 1.0 / 3.0};
    sphere.scale = {2.0, -1.0, 0.5};
    sphere.normals = NormalMode::Area;
    sphere.crease_angle = 42.42;
    sphere.material.shininess = 2047.5;
    Object torus;
    torus.mesh.primitive = Primitive::Torus;
    torus.mesh.major = 1.25;
    torus.mesh.minor = 0.3;
    torus.mesh.segments = 33;
    torus.mesh.rings = 11;
    Object ico;
    ico.mesh.primitive = Primitive::Icosphere;
    ico.mesh.subdivisions = 2;
    ico.mesh.segments = 32;
    ico.mesh.rings = 16;
    Object plane;
    plane.mesh.primitive = Primitive::Plane;
    plane.mesh.subdivisions = 5;
    Object cube;
    cube.mesh.primitive = Primitive::Cube;
    cube.material = {{0.2, 0.3, 0.4}, {0.5, 0.6, 0.7}, {0.8, 0.9, 1.0}, 1.0};
    Object file;
    file.mesh.primitive = Primitive::File;
    file.mesh.file = "/models/bunny.obj";
    file.normals = NormalMode::Uniform;
    s.objects = {sphere, torus, ico, plane, cube, file};
    return s;
}

TEST(SceneWrite, ParsesBackToTheSameScene) {
    const Scene s = busy_scene();
    const std::string text = scene_to_json(s);
    EXPECT_EQ(describe(parse_scene(text, "saved.json", "/elsewhere")), describe(s)) << text;
}

TEST(SceneWrite, DefaultSceneRoundTrips) {
    const Scene s = default_scene();
    EXPECT_EQ(describe(parse_scene(scene_to_json(s), "saved.json", "/")), describe(s));
}

TEST(SceneWrite, AutoTessellationStaysAuto) {
    const Scene s = parse_scene(R"({"objects": [{"mesh": {"primitive": "torus", "tessellation": "auto", "target_error": 0.02}}]})",
                                "auto.json", "/");
    const Scene back = parse_scene(scene_to_json(s), "saved.json", "/");
    ASSERT_EQ(back.objects.size(), 1u);
    EXPECT_TRUE(back.objects[0].mesh.auto_tessellation);
    EXPECT_EQ(back.objects[0].mesh.target_error, 0.02);
    EXPECT_EQ(back.objects[0].mesh.primitive, Primitive::Torus);
}

TEST(SceneWrite, LevelOfDetailStaysAsGiven) {
    const Scene s = parse_scene(R"({"objects": [{"mesh": {"file": "/m/a.obj", "detail": "auto", "max_error_px": 1.5}},
                                                {"mesh": {"file": "/m/b.obj", "detail": 0.125}}, {"mesh": {"file": "/m/c.obj"}}]})",
                                "lod.json", "/");
    const Scene back = parse_scene(scene_to_json(s), "saved.json", "/");
    ASSERT_EQ(back.objects.size(), 3u);
    EXPECT_TRUE(back.objects[0].mesh.auto_detail);
    EXPECT_EQ(back.objects[0].mesh.max_error_px, 1.5);
    EXPECT_FALSE(back.objects[1].mesh.auto_detail);
    EXPECT_EQ(back.objects[1].mesh.detail, 0.125);
    EXPECT_EQ(back.objects[2].mesh.detail, 1.0);
    EXPECT_EQ(scene_to_json(s).find("\"detail\": 1"), std::string::npos);  // the default is not written
}

TEST(SceneWrite, RelativeObjPathsBecomeAbsolute) {
    Scene s;
    Object o;
    o.mesh.primitive = Primitive::File;
    o.mesh.file = "models/x.obj";
    s.objects = {o};
    const Scene back = parse_scene(scene_to_json(s), "saved.json", "/somewhere/else");
    EXPECT_EQ(back.objects[0].mesh.file, (fs::current_path() / "models/x.obj").lexically_normal());
}

// "detail": "auto" in the viewer: each file's chain made once, and a zoom that changes the level asks
// for a rebuild, one that does not, none.
TEST(ViewDetail, AutoChoosesAgainAsTheCameraZooms) {
    ViewState st;
    const char* env = std::getenv("SHADELAB_TEST_DATA");
    const std::filesystem::path dir = env ? std::filesystem::path(env) : std::filesystem::path(__FILE__).parent_path() / "data";
    st.scene = parse_scene(R"({"camera": {"eye": [0, 0, 9]}, "objects": [{"mesh": {"file": "icosphere.obj", "detail": "auto",
                               "max_error_px": 2}}, {"mesh": {"primitive": "cube"}}]})",
                           "auto.json", dir);
    ensure_chains(st);
    ASSERT_EQ(st.chains.size(), 1u);
    const auto chains = object_chains(st);
    ASSERT_EQ(chains.size(), 2u);
    ASSERT_TRUE(chains[0]);
    EXPECT_FALSE(chains[1]);
    const std::shared_ptr<const LodChain> made = chains[0];
    ensure_chains(st);
    EXPECT_EQ(object_chains(st)[0], made);  // not made again
    PrepareOptions options;
    options.view_height = 120;
    options.chains = chains;
    std::vector<DetailChoice> drawn;
    for (const PreparedObject& o : prepare_scene(st.scene, options).objects) drawn.push_back(o.detail);
    EXPECT_EQ(drawn[0].share, 0.25);  // 1.78 px at this distance; 1/8 would be 3.1
    EXPECT_FALSE(auto_detail_changed(st, drawn, 120));
    zoom_camera(st.scene.camera, 0.95);  // a little closer: 1/4 is still within 2 px
    EXPECT_FALSE(auto_detail_changed(st, drawn, 120));
    zoom_camera(st.scene.camera, 0.5);   // twice as close: 1/4 is past 2 px
    EXPECT_TRUE(auto_detail_changed(st, drawn, 120));
    st.scene.camera.eye = {0, 0, 9};
    EXPECT_TRUE(auto_detail_changed(st, drawn, 480));  // a taller window sees the same error larger
    st.scene.objects[0].mesh.auto_detail = false;  // a fixed level never changes with the camera
    EXPECT_FALSE(auto_detail_changed(st, drawn, 480));
}

TEST(ViewCamera, OrbitKeepsTheDistanceAndTheTarget) {
    Camera c;
    c.eye = {1, 2, 3};
    c.target = {0.5, -1, 0};
    const double d = glm::length(c.eye - c.target);
    orbit_camera(c, 0.7, 0.3);
    EXPECT_NEAR(glm::length(c.eye - c.target), d, 1e-12);
    EXPECT_EQ(c.target, glm::dvec3(0.5, -1, 0));
    // A yaw of 2 pi comes back to the start.
    Camera y;
    orbit_camera(y, 2 * M_PI, 0);
    EXPECT_NEAR(glm::length(y.eye - Camera{}.eye), 0, 1e-12);
}

TEST(ViewCamera, YawTurnsAboutUpAndPitchRaisesTheEye) {
    Camera c;  // eye (0,0,3) looking at the origin, up +Y
    orbit_camera(c, M_PI / 2, 0);
    EXPECT_NEAR(c.eye.x, 3, 1e-12);
    EXPECT_NEAR(c.eye.y, 0, 1e-12);
    EXPECT_NEAR(c.eye.z, 0, 1e-12);
    Camera p;
    orbit_camera(p, 0, 0.5);
    EXPECT_NEAR(p.eye.y, 3 * std::sin(0.5), 1e-12);
    EXPECT_NEAR(p.eye.z, 3 * std::cos(0.5), 1e-12);
}

TEST(ViewCamera, PitchStopsShortOfThePole) {
    Camera c;
    orbit_camera(c, 0, 1.5);
    orbit_camera(c, 0, 0.2);  // would pass the pole: stops at 89 degrees
    EXPECT_NEAR(glm::dot(glm::normalize(c.eye), glm::dvec3(0, 1, 0)), std::sin(glm::radians(89.0)), 1e-12);
    EXPECT_GT(c.eye.z, 0);  // still on the same side
    orbit_camera(c, 0, -4.0);
    EXPECT_NEAR(glm::dot(glm::normalize(c.eye), glm::dvec3(0, 1, 0)), -std::sin(glm::radians(89.0)), 1e-12);
    EXPECT_NEAR(glm::length(c.eye), 3, 1e-12);
}

TEST(ViewCamera, ZoomScalesTheDistanceWithinLimits) {
    Camera c;
    zoom_camera(c, 0.5);
    EXPECT_NEAR(c.eye.z, 1.5, 1e-12);
    zoom_camera(c, 1e-9);
    EXPECT_NEAR(glm::length(c.eye - c.target), 1e-3, 1e-15);
}

TEST(ViewCamera, PanMovesTheTargetPointWithTheMouse) {
    Camera c;
    const double w = 400, h = 300;
    glm::dvec2 before;
    ASSERT_TRUE(project_to_pixel(c, c.target, w, h, before));
    EXPECT_NEAR(before.x, 200, 1e-9);
    EXPECT_NEAR(before.y, 150, 1e-9);
    pan_camera(c, 40, -25, h);
    EXPECT_NEAR(glm::length(c.eye - c.target), 3, 1e-12);
    // The old target (a world point) now appears where the mouse went.
    glm::dvec2 after;
    ASSERT_TRUE(project_to_pixel(c, glm::dvec3(0), w, h, after));
    EXPECT_NEAR(after.x, 240, 1e-9);
    EXPECT_NEAR(after.y, 125, 1e-9);
}

TEST(ViewCamera, ProjectionPutsWorldUpAtTheTop) {
    Camera c;
    glm::dvec2 px;
    ASSERT_TRUE(project_to_pixel(c, glm::dvec3(0, 0.5, 0), 100, 100, px));
    EXPECT_LT(px.y, 50);
    EXPECT_FALSE(project_to_pixel(c, glm::dvec3(0, 0, 5), 100, 100, px));  // behind the eye
}

TEST(ViewCamera, DraggedPointFollowsTheMouseAtItsDepth) {
    Camera c;
    c.eye = {1, 1, 4};
    const glm::dvec3 p(0.5, 0.2, -1);
    glm::dvec2 a, b;
    ASSERT_TRUE(project_to_pixel(c, p, 640, 480, a));
    const glm::dvec3 q = drag_in_view_plane(c, p, 30, 12, 480);
    ASSERT_TRUE(project_to_pixel(c, q, 640, 480, b));
    EXPECT_NEAR(b.x - a.x, 30, 1e-6);
    EXPECT_NEAR(b.y - a.y, 12, 1e-6);
    const glm::dvec3 forward = glm::normalize(c.target - c.eye);
    EXPECT_NEAR(glm::dot(q - p, forward), 0, 1e-12);  // same depth
}

// Framed beside the panel: the points' picture lies right of it, centred across the free part, at the
// height it had; already inside, a point set is only centred.
TEST(ViewCamera, FramedRightOfThePanel) {
    std::vector<glm::dvec3> sphere;
    for (int i = 0; i < 200; ++i) {
        const double t = i * 0.7, z = 1 - 2 * (i + 0.5) / 200;
        sphere.push_back(glm::dvec3(std::cos(t) * std::sqrt(1 - z * z), std::sin(t) * std::sqrt(1 - z * z), z));
    }
    const double w = 800, h = 600, left = 338;
    for (const double distance : {3.0, 8.0}) {
        Camera c;
        c.eye = {0, 0, distance};
        const Camera before = c;
        frame_right_of(c, sphere, w, h, left);
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9, b0 = 1e9, b1 = -1e9;
        for (const glm::dvec3& p : sphere) {
            glm::dvec2 px, was;
            ASSERT_TRUE(project_to_pixel(c, p, w, h, px));
            ASSERT_TRUE(project_to_pixel(before, p, w, h, was));
            x0 = std::min(x0, px.x), x1 = std::max(x1, px.x), y0 = std::min(y0, px.y), y1 = std::max(y1, px.y);
            b0 = std::min(b0, was.y), b1 = std::max(b1, was.y);
        }
        EXPECT_GE(x0, left) << distance;
        EXPECT_LE(x1, w) << distance;
        EXPECT_NEAR((x0 + x1) / 2, (left + w) / 2, 1.0) << distance;
        EXPECT_NEAR((y0 + y1) / 2, (b0 + b1) / 2, 1.0) << distance;  // no vertical move
        EXPECT_NEAR(glm::dot(glm::normalize(c.target - c.eye), glm::normalize(before.target - before.eye)), 1.0, 1e-12);
        if (distance == 8.0) EXPECT_NEAR(glm::length(c.eye - c.target), 8.0, 1e-12);  // it fitted: no zoom
    }
}

// A private copy of shaders/ from the embedded sources, for hot reload.
fs::path copy_shaders(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-reload-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* f : {"flat.vert", "flat.frag", "gouraud.vert", "gouraud.frag", "phong.vert", "phong.frag",
                          "lighting.glsl", "scene.glsl", "output.glsl", "probe.glsl", "shared.h"}) {
        std::ofstream(dir / f, std::ios::binary) << embedded_glsl(f);
    }
    return dir;
}

TEST(HotReload, CompilesEveryVariantFromAFolder) {
    const fs::path dir = copy_shaders("ok");
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
        VariantSpirv v = compile_variant(dir, s);
        EXPECT_TRUE(v.ok()) << v.error;
        EXPECT_FALSE(v.vert.empty());
        EXPECT_FALSE(v.frag.empty());
        EXPECT_FALSE(v.probe_vert.empty());  // and with PROBE, for a pinned probe
        EXPECT_FALSE(v.probe_frag.empty());
        EXPECT_NE(v.frag, v.probe_frag);
    }
    fs::remove_all(dir);
}

TEST(HotReload, NoticesAChangeAndABrokenShaderIsAMessage) {
    const fs::path dir = copy_shaders("broken");
    ShaderWatch w = watch_shaders(dir);
    EXPECT_FALSE(shaders_changed(w));
    // The folder's own included file breaks: every variant that includes it reports where.
    {
        std::ofstream out(dir / "lighting.glsl", std::ios::app);
        out << "\nthis is not GLSL;\n";
    }
    EXPECT_TRUE(shaders_changed(w));
    EXPECT_FALSE(shaders_changed(w));
    VariantSpirv v = compile_variant(dir, Shading::Phong);
    EXPECT_FALSE(v.ok());
    EXPECT_TRUE(v.vert.empty() && v.frag.empty());
    EXPECT_NE(v.error.find("lighting.glsl"), std::string::npos) << v.error;
    fs::remove(dir / "phong.frag");
    EXPECT_TRUE(shaders_changed(w));
    EXPECT_NE(compile_variant(dir, Shading::Phong).error.find("phong.frag: cannot read file"), std::string::npos);
    fs::remove_all(dir);
}

TEST(HotReload, AMissingFolderNeverChanges) {
    ShaderWatch w = watch_shaders("/nonexistent/shadelab-shaders");
    EXPECT_FALSE(shaders_changed(w));
}

TEST(HeatMap, EqualPixelsAreBlackAndTheScaleSaturates) {
    EXPECT_EQ(heat_colour(0), glm::vec3(0));
    EXPECT_EQ(heat_colour(-1), glm::vec3(0));
    EXPECT_EQ(heat_colour(1), glm::vec3(1));
    EXPECT_EQ(heat_colour(7), glm::vec3(1));
    // Brighter as the difference grows.
    float last = -1;
    for (int i = 0; i <= 20; ++i) {
        const glm::vec3 c = heat_colour(float(i) / 20);
        const float luma = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
        EXPECT_GE(luma, last) << i;
        last = luma;
    }
    ImageF a(2, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1)), b = a;
    b.at(1, 0).g = 0.55f;
    float largest = 0;
    const ImageF m = difference_heatmap(a, b, 0.1f, largest);
    EXPECT_NEAR(largest, 0.05f, 1e-6f);
    EXPECT_EQ(glm::vec3(m.at(0, 0)), glm::vec3(0));
    const glm::vec3 half = heat_colour(0.5f);
    EXPECT_NEAR(m.at(1, 0).r, half.r, 1e-5f);
    EXPECT_NEAR(m.at(1, 0).g, half.g, 1e-5f);
    // A NaN is no black: it weighs as the whole range, as in compare's metrics.
    b.at(0, 0).r = std::nanf("");
    const ImageF n = difference_heatmap(a, b, 0.1f, largest);
    EXPECT_EQ(largest, 1.0f);
    EXPECT_EQ(glm::vec3(n.at(0, 0)), glm::vec3(1));
}

TEST(HeatMap, ReferenceIsPhongFinerWithAnalyticNormals) {
    Scene s = busy_scene();
    const Scene r = heat_reference_scene(s);
    EXPECT_EQ(r.shading, Shading::Phong);
    EXPECT_GE(r.objects[0].mesh.segments, 256);  // sphere 17 x 9
    EXPECT_GE(r.objects[0].mesh.rings, 128);
    EXPECT_EQ(r.objects[0].normals, NormalMode::Mesh);
    EXPECT_EQ(r.objects[2].mesh.subdivisions, 4);  // icosphere 2 -> 4
    EXPECT_EQ(r.objects[5].normals, NormalMode::Uniform);  // an OBJ keeps what it has
    EXPECT_EQ(describe(Scene{r.camera, r.background, s.shading, r.lights, s.objects}).substr(0, 200),
              describe(s).substr(0, 200));  // camera, background and lights unchanged
}

} // namespace
} // namespace shadelab
