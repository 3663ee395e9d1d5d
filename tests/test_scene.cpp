// The scene reader: defaults, a full file, and one exact message per kind of mistake, since the message
// (file and JSON path) is the whole interface a user sees when a scene is wrong.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "scene/scene.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

Scene parse(const std::string& text) { return parse_scene(text, "scene.json", "/base"); }

// The InputError message for `text`, or a marker that makes the comparison fail readably.
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("(not an InputError) ") + e.what();
    }
    return "(no error)";
}

std::string v3(const glm::dvec3& v) {
    std::ostringstream s;
    s << "(" << v.x << "," << v.y << "," << v.z << ")";
    return s.str();
}

// Every field, so that two scenes compare as strings and a mismatch shows where.
std::string describe(const Scene& s) {
    std::ostringstream o;
    const Camera& c = s.camera;
    o << "camera " << v3(c.eye) << v3(c.target) << v3(c.up) << " " << c.fov_y << " " << c.near << " " << c.far
      << "\nbackground " << v3(s.background) << "\nshading " << to_string(s.shading) << "\n";
    for (const Light& l : s.lights)
        o << "light " << int(l.type) << v3(l.position) << v3(l.direction) << v3(l.ambient) << v3(l.diffuse)
          << v3(l.specular) << "\n";
    for (const Object& b : s.objects) {
        const MeshSpec& m = b.mesh;
        o << "object " << int(m.primitive) << " " << m.segments << " " << m.rings << " " << m.subdivisions << " "
          << m.major << " " << m.minor << " " << m.file << v3(b.translate) << v3(b.rotate) << v3(b.scale) << " "
          << int(b.normals) << " " << b.crease_angle << v3(b.material.ambient) << v3(b.material.diffuse)
          << v3(b.material.specular) << " " << b.material.shininess << "\n";
    }
    return o.str();
}

fs::path scenes_dir() {
    if (const char* env = std::getenv("SHADELAB_SCENES")) return env;
    return fs::path(__FILE__).parent_path() / ".." / "scenes";
}

TEST(Shading, NamesRoundTrip) {
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::BlinnPhong}) {
        Shading back = Shading::Flat;
        ASSERT_TRUE(parse_shading(to_string(s), back));
        EXPECT_EQ(back, s);
    }
    EXPECT_STREQ(to_string(Shading::BlinnPhong), "blinn-phong");
    Shading out = Shading::Gouraud;
    EXPECT_FALSE(parse_shading("Phong", out));
    EXPECT_FALSE(parse_shading("", out));
    EXPECT_EQ(out, Shading::Gouraud);
}

TEST(SceneJson, EmptyObjectIsTheDefaultScene) {
    const Scene s = parse("{}");
    EXPECT_EQ(s.shading, Shading::Phong);
    EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 3));
    EXPECT_EQ(s.camera.fov_y, 45);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    EXPECT_EQ(s.lights[0].position, glm::dvec3(2, 2, 2));
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].mesh.primitive, Primitive::Sphere);
    EXPECT_EQ(s.objects[0].mesh.segments, 64);
    EXPECT_EQ(s.objects[0].mesh.rings, 32);
    EXPECT_EQ(s.objects[0].material.shininess, 50);
    EXPECT_EQ(describe(s), describe(default_scene()));
    // An object that says nothing is the default object.
    EXPECT_EQ(describe(parse(R"({"objects": [{}], "lights": [{}]})")), describe(default_scene()));
}

TEST(SceneJson, EmptyArraysStayEmpty) {
    const Scene s = parse(R"({"lights": [], "objects": []})");
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.objects.empty());
}

TEST(SceneJson, FullFile) {
    const Scene s = parse(R"({
      "camera": {"eye": [1, 2, 5], "target": [0, 1, 0], "up": [0, 0, 1], "fov_y": 60, "near": 0.5, "far": 50},
      "background": [0.1, 0.2, 0.3],
      "shading": "blinn-phong",
      "lights": [
        {"type": "point", "position": [3, 4, 5], "ambient": [0, 0, 0], "diffuse": [2, 2, 2], "specular": [0.5, 0.5, 0.5]},
        {"type": "directional", "direction": [1, -1, 0], "diffuse": [0.25, 0.5, 0.75]}
      ],
      "objects": [
        {"mesh": {"primitive": "torus", "major": 2, "minor": 0.5, "segments": 10, "rings": 5},
         "translate": [1, 0, -1], "rotate": [90, 0, 45], "scale": [1, 2, -1], "normals": "angle", "crease_angle": 30,
         "material": {"ambient": [0.1, 0, 0], "diffuse": [0.9, 0, 0], "specular": [0.2, 0.2, 0.2], "shininess": 8}},
        {"mesh": {"primitive": "icosphere", "subdivisions": 0}},
        {"mesh": {"primitive": "plane"}},
        {"mesh": {"primitive": "cube"}, "normals": "uniform"},
        {"mesh": {"primitive": "sphere"}, "normals": "area"}
      ]})");
    EXPECT_EQ(s.camera.eye, glm::dvec3(1, 2, 5));
    EXPECT_EQ(s.camera.target, glm::dvec3(0, 1, 0));
    EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.camera.fov_y, 60);
    EXPECT_EQ(s.camera.near, 0.5);
    EXPECT_EQ(s.camera.far, 50);
    EXPECT_EQ(s.background, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(s.shading, Shading::BlinnPhong);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].position, glm::dvec3(3, 4, 5));
    EXPECT_EQ(s.lights[0].ambient, glm::dvec3(0));
    EXPECT_EQ(s.lights[0].diffuse, glm::dvec3(2));  // brighter than white is allowed
    EXPECT_EQ(s.lights[0].specular, glm::dvec3(0.5));
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    EXPECT_EQ(s.lights[1].direction, glm::dvec3(1, -1, 0));
    EXPECT_EQ(s.lights[1].ambient, glm::dvec3(0.1));  // unset: the default
    EXPECT_EQ(s.lights[1].diffuse, glm::dvec3(0.25, 0.5, 0.75));
    ASSERT_EQ(s.objects.size(), 5u);
    const Object& t = s.objects[0];
    EXPECT_EQ(t.mesh.primitive, Primitive::Torus);
    EXPECT_EQ(t.mesh.major, 2);
    EXPECT_EQ(t.mesh.minor, 0.5);
    EXPECT_EQ(t.mesh.segments, 10);
    EXPECT_EQ(t.mesh.rings, 5);
    EXPECT_EQ(t.translate, glm::dvec3(1, 0, -1));
    EXPECT_EQ(t.rotate, glm::dvec3(90, 0, 45));
    EXPECT_EQ(t.scale, glm::dvec3(1, 2, -1));  // negative: a mirror
    EXPECT_EQ(t.normals, NormalMode::Angle);
    EXPECT_EQ(t.crease_angle, 30);
    EXPECT_EQ(t.material.ambient, glm::dvec3(0.1, 0, 0));
    EXPECT_EQ(t.material.diffuse, glm::dvec3(0.9, 0, 0));
    EXPECT_EQ(t.material.specular, glm::dvec3(0.2));
    EXPECT_EQ(t.material.shininess, 8);
    EXPECT_EQ(s.objects[1].mesh.primitive, Primitive::Icosphere);
    EXPECT_EQ(s.objects[1].mesh.subdivisions, 0);
    EXPECT_EQ(s.objects[2].mesh.primitive, Primitive::Plane);
    EXPECT_EQ(s.objects[2].mesh.subdivisions, 8);
    EXPECT_EQ(s.objects[3].mesh.primitive, Primitive::Cube);
    EXPECT_EQ(s.objects[3].normals, NormalMode::Uniform);
    EXPECT_EQ(s.objects[4].mesh.segments, 32);  // the primitive's defaults, not the default object's
    EXPECT_EQ(s.objects[4].mesh.rings, 16);
    EXPECT_EQ(s.objects[4].normals, NormalMode::Area);
}

TEST(SceneJson, PrimitiveDefaults) {
    const Scene s = parse(R"({"objects": [{"mesh": {"primitive": "torus"}}, {"mesh": {"primitive": "icosphere"}}]})");
    EXPECT_EQ(s.objects[0].mesh.major, 1);
    EXPECT_EQ(s.objects[0].mesh.minor, 0.4);
    EXPECT_EQ(s.objects[0].mesh.segments, 48);
    EXPECT_EQ(s.objects[0].mesh.rings, 24);
    EXPECT_EQ(s.objects[1].mesh.subdivisions, 3);
}

TEST(SceneJson, ScaleAsNumberOrArray) {
    EXPECT_EQ(parse(R"({"objects": [{"scale": 2.5}]})").objects[0].scale, glm::dvec3(2.5));
    EXPECT_EQ(parse(R"({"objects": [{"scale": -1}]})").objects[0].scale, glm::dvec3(-1));
    EXPECT_EQ(parse(R"({"objects": [{"scale": [2, 1, 0.5]}]})").objects[0].scale, glm::dvec3(2, 1, 0.5));
}

TEST(SceneJson, ObjPathResolvesAgainstBaseDir) {
    const Scene s = parse_scene(R"({"objects": [{"mesh": {"file": "models/bunny.obj"}}, {"mesh": {"file": "/abs/x.obj"}}]})",
                                "scene.json", "/home/me/scenes");
    EXPECT_EQ(s.objects[0].mesh.primitive, Primitive::File);
    EXPECT_EQ(s.objects[0].mesh.file, fs::path("/home/me/scenes/models/bunny.obj"));
    EXPECT_EQ(s.objects[1].mesh.file, fs::path("/abs/x.obj"));
    // No folder (a scene named on the command line without one): relative to the working directory.
    EXPECT_EQ(parse_scene(R"({"objects": [{"mesh": {"file": "a.obj"}}]})", "s.json", "").objects[0].mesh.file,
              fs::path("a.obj"));
}

TEST(SceneJson, IntegralFloatsCountAsIntegers) {
    EXPECT_EQ(parse(R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 8.0}}]})").objects[0].mesh.segments, 8);
}

TEST(SceneJsonErrors, ParseErrorsGiveLineAndColumn) {
    EXPECT_EQ(error_of("{\n  \"shading\": \"phong\",\n"), "scene.json:3:1: parse error: unexpected end of input; expected string literal");
    EXPECT_EQ(error_of("{\"a\":\n  [1, 2,,]}"), "scene.json:2:9: parse error: unexpected ','; expected '[', '{', or a literal");
    EXPECT_EQ(error_of("{\"shading\": NaN}"), "scene.json:1:13: parse error: invalid literal");
    EXPECT_EQ(error_of(""), "scene.json:1:1: parse error: unexpected end of input; expected '[', '{', or a literal");
    EXPECT_EQ(error_of("{} x"), "scene.json:1:4: parse error: invalid literal; expected end of input");
    // Columns count characters: the two-byte é is one column.
    EXPECT_EQ(error_of("{\"é\": ]}").rfind("scene.json:1:7: parse error: ", 0), 0u) << error_of("{\"é\": ]}");
    // A number too large for a double points at the number.
    EXPECT_EQ(error_of("{\"camera\": {\"fov_y\": 1e999}}"), "scene.json:1:22: parse error: number overflow parsing '1e999'");
    EXPECT_EQ(error_of("{\"background\": [0,\n -1e400, 0]}"), "scene.json:2:2: parse error: number overflow parsing '-1e400'");
    // Deep nesting is only memory, never recursion: it parses, and the reader rejects it.
    const std::string deep = "{\"camera\": {\"eye\": " + std::string(100000, '[') + std::string(100000, ']') + "}}";
    EXPECT_EQ(error_of(deep), "scene.json: camera.eye: must be an array of 3 numbers, not 1");
}

TEST(SceneJsonErrors, Structure) {
    EXPECT_EQ(error_of("[]"), "scene.json: top level: must be an object");
    EXPECT_EQ(error_of(R"({"camera": {"fovy": 45}})"), "scene.json: camera.fovy: unknown key");
    EXPECT_EQ(error_of(R"({"objects": [{}, {"material": {"shine": 3}}]})"), "scene.json: objects[1].material.shine: unknown key");
    EXPECT_EQ(error_of(R"({"camera": {"eye": [0, 0, 3], "eye": [0, 0, 4]}})"), "scene.json: camera.eye: duplicate key");
    EXPECT_EQ(error_of(R"({"objects": [{}, {"scale": 1, "scale": 2}]})"), "scene.json: objects[1].scale: duplicate key");
    // An unknown key that is not a plain name is quoted, control characters escaped: one line.
    EXPECT_EQ(error_of(R"({"camera": {"a.b\n": 1}})"), "scene.json: camera[\"a.b\\u000a\"]: unknown key");
    EXPECT_EQ(error_of(R"({"camera": []})"), "scene.json: camera: must be an object");
    EXPECT_EQ(error_of(R"({"lights": {}})"), "scene.json: lights: must be an array");
    EXPECT_EQ(error_of(R"({"objects": [3]})"), "scene.json: objects[0]: must be an object");
}

TEST(SceneJsonErrors, Types) {
    EXPECT_EQ(error_of(R"({"camera": {"fov_y": "45"}})"), "scene.json: camera.fov_y: must be a number");
    EXPECT_EQ(error_of(R"({"camera": {"fov_y": "NaN"}})"), "scene.json: camera.fov_y: must be a number");
    EXPECT_EQ(error_of(R"({"camera": {"near": true}})"), "scene.json: camera.near: must be a number");
    EXPECT_EQ(error_of(R"({"camera": {"eye": [0, 0]}})"), "scene.json: camera.eye: must be an array of 3 numbers, not 2");
    EXPECT_EQ(error_of(R"({"camera": {"eye": 3}})"), "scene.json: camera.eye: must be an array of 3 numbers");
    EXPECT_EQ(error_of(R"({"camera": {"eye": [0, 0, "Inf"]}})"), "scene.json: camera.eye[2]: must be a number");
    EXPECT_EQ(error_of(R"({"shading": 1})"), "scene.json: shading: must be a string");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 2.5}}]})"),
              "scene.json: objects[0].mesh.segments: must be an integer");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "rings": "8"}}]})"),
              "scene.json: objects[0].mesh.rings: must be an integer");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "rings": 18446744073709551615}}]})"),
              "scene.json: objects[0].mesh.rings: too large: at most 4096");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "rings": -9223372036854775808}}]})"),
              "scene.json: objects[0].mesh.rings: must be >= 2");
    EXPECT_EQ(error_of(R"({"objects": [{"translate": [1e7, 0, 0]}]})"),
              "scene.json: objects[0].translate[0]: too large: at most 1e6 in magnitude");
}

TEST(SceneJsonErrors, Ranges) {
    EXPECT_EQ(error_of(R"({"objects": [{"material": {"shininess": 0}}]})"), "scene.json: objects[0].material.shininess: must be > 0");
    EXPECT_EQ(error_of(R"({"objects": [{"material": {"shininess": -1}}]})"), "scene.json: objects[0].material.shininess: must be > 0");
    EXPECT_EQ(error_of(R"({"objects": [{"material": {"diffuse": [1, -0.1, 0]}}]})"),
              "scene.json: objects[0].material.diffuse[1]: must be >= 0");
    EXPECT_EQ(error_of(R"({"background": [0, 0, -1]})"), "scene.json: background[2]: must be >= 0");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 1e9}}]})"),
              "scene.json: objects[0].mesh.segments: too large: at most 4096");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "segments": 2}}]})"),
              "scene.json: objects[0].mesh.segments: must be >= 3");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "rings": 1}}]})"),
              "scene.json: objects[0].mesh.rings: must be >= 2");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "icosphere", "subdivisions": 9}}]})"),
              "scene.json: objects[0].mesh.subdivisions: too large: at most 8");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "plane", "subdivisions": 0}}]})"),
              "scene.json: objects[0].mesh.subdivisions: must be >= 1");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "plane", "subdivisions": 2049}}]})"),
              "scene.json: objects[0].mesh.subdivisions: too large: at most 2048");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "torus", "minor": 0}}]})"),
              "scene.json: objects[0].mesh.minor: must be > 0");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "torus", "major": 1, "minor": 1}}]})"),
              "scene.json: objects[0].mesh.minor: must be less than major (1)");
    EXPECT_EQ(error_of(R"({"objects": [{"scale": 0}]})"), "scene.json: objects[0].scale: must not be zero (magnitude at least 1e-6)");
    EXPECT_EQ(error_of(R"({"objects": [{"scale": [1, 0, 1]}]})"),
              "scene.json: objects[0].scale[1]: must not be zero (magnitude at least 1e-6)");
    EXPECT_EQ(error_of(R"({"objects": [{"crease_angle": 181}]})"), "scene.json: objects[0].crease_angle: must be in [0, 180]");
    EXPECT_EQ(error_of(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
              "scene.json: lights[0].direction: must not be zero (length at least 1e-6)");
    // Squared in float by the shader's normalize, 1e-20 is 0: the light lit nothing but its ambient.
    EXPECT_EQ(error_of(R"({"lights": [{"type": "directional", "direction": [1e-20, 0, 0]}]})"),
              "scene.json: lights[0].direction: must not be zero (length at least 1e-6)");
    EXPECT_NO_THROW(parse_scene(R"({"lights": [{"type": "directional", "direction": [1e-6, 0, 0]}]})", "scene.json", "."));
}

TEST(SceneJsonErrors, Camera) {
    EXPECT_EQ(error_of(R"({"camera": {"fov_y": 0}})"), "scene.json: camera.fov_y: must be > 0 and < 180");
    EXPECT_EQ(error_of(R"({"camera": {"fov_y": 180}})"), "scene.json: camera.fov_y: must be > 0 and < 180");
    EXPECT_EQ(error_of(R"({"camera": {"near": 0}})"), "scene.json: camera.near: must be > 0");
    EXPECT_EQ(error_of(R"({"camera": {"near": 10, "far": 10}})"), "scene.json: camera.far: must be greater than near (10)");
    EXPECT_EQ(error_of(R"({"camera": {"near": 200}})"), "scene.json: camera.far: must be greater than near (200)");
    // A range the depth buffer cannot hold: every depth rounded to the clear value, and nothing showed.
    EXPECT_EQ(error_of(R"({"camera": {"near": 1e-7, "far": 100}})"),
              "scene.json: camera.far: must be at most 1e6 times near (1e-07): the depth buffer cannot tell depths apart over more");
    EXPECT_NO_THROW(parse_scene(R"({"camera": {"near": 1e-4, "far": 100}})", "scene.json", "."));
    EXPECT_EQ(error_of(R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})"),
              "scene.json: camera.target: must be at least 1e-6 away from eye");
    EXPECT_EQ(error_of(R"({"camera": {"eye": [0, 5, 0]}})"),
              "scene.json: camera.up: must not be parallel to the view direction (target - eye)");
    EXPECT_EQ(error_of(R"({"camera": {"up": [0, 0, 0]}})"), "scene.json: camera.up: must be non-zero");
    // Only the direction of up matters, however small.
    EXPECT_EQ(parse(R"({"camera": {"up": [0, 1e-300, 0]}})").camera.up, glm::dvec3(0, 1e-300, 0));
    EXPECT_EQ(error_of(R"({"camera": {"up": [0, 0, -1e-300]}})"),
              "scene.json: camera.up: must not be parallel to the view direction (target - eye)");
}

TEST(SceneJsonErrors, Names) {
    EXPECT_EQ(error_of(R"({"shading": "gouraudd"})"),
              "scene.json: shading: unknown shading \"gouraudd\" (flat, gouraud, phong, blinn-phong)");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "cone"}}]})"),
              "scene.json: objects[0].mesh.primitive: unknown primitive \"cone\" (sphere, icosphere, torus, cube, plane)");
    EXPECT_EQ(error_of(R"({"objects": [{"normals": "smooth"}]})"),
              "scene.json: objects[0].normals: unknown normal mode \"smooth\" (mesh, angle, area, uniform)");
    EXPECT_EQ(error_of(R"({"lights": [{}, {"type": "spot"}]})"),
              "scene.json: lights[1].type: unknown light type \"spot\" (point, directional)");
}

TEST(SceneJsonErrors, KeysThatBelongElsewhere) {
    EXPECT_EQ(error_of(R"({"lights": [{"direction": [0, -1, 0]}]})"), "scene.json: lights[0].direction: unknown key for a point light");
    EXPECT_EQ(error_of(R"({"lights": [{"type": "directional", "position": [0, 1, 0]}]})"),
              "scene.json: lights[0].position: unknown key for a directional light");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "subdivisions": 2}}]})"),
              "scene.json: objects[0].mesh.subdivisions: unknown key for a sphere");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "cube", "segments": 2}}]})"),
              "scene.json: objects[0].mesh.segments: unknown key for a cube");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"primitive": "sphere", "file": "a.obj"}}]})"),
              "scene.json: objects[0].mesh: has both \"primitive\" and \"file\": give one");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"segments": 8}}]})"), "scene.json: objects[0].mesh: needs \"primitive\" or \"file\"");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"file": "a.obj", "segments": 8}}]})"),
              "scene.json: objects[0].mesh.segments: unknown key for a mesh file");
    EXPECT_EQ(error_of(R"({"objects": [{"mesh": {"file": ""}}]})"), "scene.json: objects[0].mesh.file: must not be empty");
}

TEST(SceneJsonErrors, TooManyLights) {
    std::string lights = "[{}";
    for (int i = 1; i < kMaxLights; ++i) lights += ", {}";
    EXPECT_EQ(parse("{\"lights\": " + lights + "]}").lights.size(), size_t(kMaxLights));
    EXPECT_EQ(error_of("{\"lights\": " + lights + ", {}]}"), "scene.json: lights: too many lights: at most 8");
}

TEST(SceneJsonErrors, MessagesAreOneLine) {
    for (const char* text : {"{\"a\":\n\"x\ny\"}", "{\"shading\": \"a\\nb\"}", "{\"\\u0000\": 1}"}) {
        const std::string m = error_of(text);
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        EXPECT_EQ(m.find('\0'), std::string::npos) << m;
    }
    EXPECT_EQ(error_of("{\"shading\": \"a\\nb\"}"), "scene.json: shading: unknown shading \"a\\u000ab\" (flat, gouraud, phong, blinn-phong)");
}

TEST(LoadScene, FileErrorsNameThePath) {
    // A private folder: two builds' test runs may share /tmp.
    const char* out = std::getenv("SHADELAB_TEST_OUT");
    const fs::path dir = (out ? fs::path(out) : fs::temp_directory_path()) /
                         ("test_scene_" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    const fs::path missing = dir / "missing.json";
    fs::remove(missing);
    try {
        load_scene(missing);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot read file");
    }
    try {
        load_scene(dir);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), dir.string() + ": cannot read file");
    }
    const fs::path bad = dir / "bad.json";
    std::ofstream(bad) << "{\"objects\": [{\"mesh\": {\"file\": \"m.obj\"}}], \"shading\": \"x\"}";
    try {
        load_scene(bad);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), bad.string() + ": shading: unknown shading \"x\" (flat, gouraud, phong, blinn-phong)");
    }
    const fs::path good = dir / "good.json";
    std::ofstream(good) << "{\"objects\": [{\"mesh\": {\"file\": \"m.obj\"}}]}";
    EXPECT_EQ(load_scene(good).objects[0].mesh.file, dir / "m.obj");
    fs::remove_all(dir);
}

TEST(ExampleScenes, EveryFileParses) {
    const fs::path dir = scenes_dir();
    ASSERT_TRUE(fs::is_directory(dir)) << dir << " (set SHADELAB_SCENES)";
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW(load_scene(entry.path()));
        ++count;
    }
    EXPECT_GE(count, 8);
}

TEST(ExampleScenes, DefaultJsonIsTheDefaultScene) {
    EXPECT_EQ(describe(load_scene(scenes_dir() / "default.json")), describe(default_scene()));
}

} // namespace
} // namespace shadelab
