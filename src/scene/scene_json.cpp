// Scene files: JSON in, a checked Scene out. Scene files are edited by hand, so every message names the
// file and the JSON path of the mistake, and nothing is silently ignored or guessed.
#include "scene/scene_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/json_text.h"
#include "util/error.h"

namespace shadelab {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// The most far / near may be: a float depth buffer keeps every depth within `far` at least 16 of its
// steps below 1.
constexpr double kMaxDepthRange = 1e6;
// Tessellation caps, so that a hostile file cannot make the mesh builder allocate gigabytes.
constexpr int kMaxSegments = 4096;            // per direction, for sphere and torus
constexpr int kMaxIcoSubdivisions = 8;        // 20 * 4^8 = 1.3M triangles
constexpr int kMaxPlaneSubdivisions = 2048;   // 2 * 2048^2 = 8.4M triangles
constexpr std::size_t kMaxSceneBytes = 16u << 20;  // a scene file is a few hundred bytes

// The default object: the seed's sphere, finer than the "sphere" primitive's own defaults.
Object default_object() {
    Object o;
    o.mesh.segments = 64;
    o.mesh.rings = 32;
    return o;
}

// Reads the DOM, checking as it goes. Each function gets the value and its JSON path; optional fields
// are read by the opt_* helpers, which leave `out` at its default when the key is absent.
struct Reader {
    const std::string& name;
    const fs::path& base_dir;

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw InputError(name + ": " + path + ": " + what);
    }

    static const json* find(const json& obj, const char* key) {
        const auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }
    const json& object(const json& j, const std::string& path) const {
        if (!j.is_object()) fail(path, "must be an object");
        return j;
    }
    // `owner` says whose keys these are where the same key is fine elsewhere ("for a point light").
    void check_keys(const json& obj, const std::string& path, std::initializer_list<std::string_view> allowed,
                    const std::string& owner = {}) const {
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
                fail(child(path, it.key()), owner.empty() ? "unknown key" : "unknown key for " + owner);
        }
    }
    std::string string(const json& j, const std::string& path) const {
        if (!j.is_string()) fail(path, "must be a string");
        return j.get<std::string>();
    }
    double number(const json& j, const std::string& path) const {
        if (!j.is_number()) fail(path, "must be a number");
        const double v = j.get<double>();
        if (!std::isfinite(v)) fail(path, "must be finite");
        if (std::fabs(v) > kMaxMagnitude) fail(path, "too large: at most 1e6 in magnitude");
        return v;
    }
    // An integral value written as a float (64.0, 1e9) counts as an integer, so that 1e9 gets the
    // more useful "too large" rather than "must be an integer".
    int integer(const json& j, const std::string& path, int lo, int hi) const {
        if (!j.is_number()) fail(path, "must be an integer");
        const double v = j.get<double>();
        if (!std::isfinite(v) || std::floor(v) != v) fail(path, "must be an integer");
        if (v < lo) fail(path, "must be >= " + std::to_string(lo));
        if (v > hi) fail(path, "too large: at most " + std::to_string(hi));
        return static_cast<int>(v);
    }
    glm::dvec3 vec3(const json& j, const std::string& path) const {
        if (!j.is_array()) fail(path, "must be an array of 3 numbers");
        if (j.size() != 3) fail(path, "must be an array of 3 numbers, not " + std::to_string(j.size()));
        return {number(j[0], element(path, 0)), number(j[1], element(path, 1)), number(j[2], element(path, 2))};
    }
    // Colours are not capped at 1: a light may be brighter than white.
    glm::dvec3 colour(const json& j, const std::string& path) const {
        const glm::dvec3 c = vec3(j, path);
        for (int i = 0; i < 3; ++i)
            if (c[i] < 0) fail(element(path, static_cast<std::size_t>(i)), "must be >= 0");
        return c;
    }

    void opt_number(const json& obj, const std::string& path, const char* key, double& out) const {
        if (const json* v = find(obj, key)) out = number(*v, child(path, key));
    }
    void opt_int(const json& obj, const std::string& path, const char* key, int lo, int hi, int& out) const {
        if (const json* v = find(obj, key)) out = integer(*v, child(path, key), lo, hi);
    }
    void opt_vec3(const json& obj, const std::string& path, const char* key, glm::dvec3& out) const {
        if (const json* v = find(obj, key)) out = vec3(*v, child(path, key));
    }
    void opt_colour(const json& obj, const std::string& path, const char* key, glm::dvec3& out) const {
        if (const json* v = find(obj, key)) out = colour(*v, child(path, key));
    }

    Camera camera(const json& j, const std::string& path) const {
        object(j, path);
        check_keys(j, path, {"eye", "target", "up", "fov_y", "near", "far"});
        Camera c;
        opt_vec3(j, path, "eye", c.eye);
        opt_vec3(j, path, "target", c.target);
        opt_vec3(j, path, "up", c.up);
        opt_number(j, path, "fov_y", c.fov_y);
        opt_number(j, path, "near", c.near);
        opt_number(j, path, "far", c.far);
        if (!(c.fov_y > 0 && c.fov_y < 180)) fail(child(path, "fov_y"), "must be > 0 and < 180");
        if (!(c.near > 0)) fail(child(path, "near"), "must be > 0");
        if (!(c.far > c.near)) fail(child(path, "far"), "must be greater than near (" + num(c.near) + ")");
        // Depth is 1 - near/z + near/far in a 32-bit float buffer, whose steps below 1 are 6e-8: with
        // near 1e-7 and far 100 every depth rounded to 1, the clear value, and the sphere vanished.
        if (c.far > kMaxDepthRange * c.near)
            fail(child(path, "far"), "must be at most 1e6 times near (" + num(c.near) + "): the depth buffer cannot tell depths apart over more");
        const glm::dvec3 view = c.target - c.eye;
        if (glm::length(view) < kMinLength) fail(child(path, "target"), "must be at least 1e-6 away from eye");
        if (c.up == glm::dvec3(0)) fail(child(path, "up"), "must be non-zero");
        // The sine of the angle between them; nearly parallel makes lookAt's basis numerically useless.
        // Dividing by the largest component first keeps a tiny up (1e-300) from underflowing to NaN.
        glm::dvec3 u = c.up / std::max({std::fabs(c.up.x), std::fabs(c.up.y), std::fabs(c.up.z)});
        u /= glm::length(u);
        if (!(glm::length(glm::cross(u, view / glm::length(view))) >= 1e-6))
            fail(child(path, "up"), "must not be parallel to the view direction (target - eye)");
        return c;
    }

    Light light(const json& j, const std::string& path) const {
        object(j, path);
        Light l;
        std::string type = "point";
        if (const json* t = find(j, "type")) type = string(*t, child(path, "type"));
        if (type == "point") {
            check_keys(j, path, {"type", "position", "ambient", "diffuse", "specular"}, "a point light");
            opt_vec3(j, path, "position", l.position);
        } else if (type == "directional") {
            l.type = LightType::Directional;
            check_keys(j, path, {"type", "direction", "ambient", "diffuse", "specular"}, "a directional light");
            opt_vec3(j, path, "direction", l.direction);
            // The shader normalises it in float, where a length of 1e-20 squares to 0: such a light
            // lit nothing but its ambient term, as a typo's would.
            if (!(glm::length(l.direction) >= kMinLength)) fail(child(path, "direction"), "must not be zero (length at least 1e-6)");
        } else {
            fail(child(path, "type"), "unknown light type " + quote_text(type) + " (point, directional)");
        }
        opt_colour(j, path, "ambient", l.ambient);
        opt_colour(j, path, "diffuse", l.diffuse);
        opt_colour(j, path, "specular", l.specular);
        return l;
    }

    // "tessellation": "auto" with an optional "target_error" in (0, 1]; explicit counts then make no sense.
    void auto_tessellation(const json& j, const std::string& path, MeshSpec& m) const {
        const json* t = find(j, "tessellation");
        const json* e = find(j, "target_error");
        if (!t) {
            if (e) fail(child(path, "target_error"), "needs \"tessellation\": \"auto\"");
            return;
        }
        if (string(*t, child(path, "tessellation")) != "auto") fail(child(path, "tessellation"), "must be \"auto\"");
        for (const char* key : {"segments", "rings", "subdivisions"})
            if (find(j, key)) fail(child(path, key), "not with \"tessellation\": \"auto\"");
        m.auto_tessellation = true;
        if (e) {
            m.target_error = number(*e, child(path, "target_error"));
            if (!(m.target_error > 0 && m.target_error <= 1)) fail(child(path, "target_error"), "must be > 0 and <= 1");
        }
    }

    // "detail": a share of the authored triangles in (0, 1], or "auto" with an optional "max_error_px" > 0.
    void detail(const json& j, const std::string& path, MeshSpec& m) const {
        const json* d = find(j, "detail");
        const json* e = find(j, "max_error_px");
        if (d && d->is_string()) {
            if (string(*d, child(path, "detail")) != "auto") fail(child(path, "detail"), "must be \"auto\" or a share of the authored triangles in (0, 1]");
            m.auto_detail = true;
        } else if (d) {
            m.detail = number(*d, child(path, "detail"));
            if (!(m.detail > 0 && m.detail <= 1)) fail(child(path, "detail"), "must be \"auto\" or a share of the authored triangles in (0, 1]");
        }
        if (!e) return;
        if (!m.auto_detail) fail(child(path, "max_error_px"), "needs \"detail\": \"auto\"");
        m.max_error_px = number(*e, child(path, "max_error_px"));
        if (!(m.max_error_px > 0)) fail(child(path, "max_error_px"), "must be > 0 (pixels)");
    }

    MeshSpec mesh(const json& j, const std::string& path) const {
        object(j, path);
        const json* prim = find(j, "primitive");
        const json* file = find(j, "file");
        if (prim && file) fail(path, "has both \"primitive\" and \"file\": give one");
        if (!prim && !file) fail(path, "needs \"primitive\" or \"file\"");
        MeshSpec m;
        if (file) {
            check_keys(j, path, {"file", "detail", "max_error_px"}, "a mesh file");
            const std::string p = string(*file, child(path, "file"));
            if (p.empty()) fail(child(path, "file"), "must not be empty");
            if (p.find('\0') != std::string::npos) fail(child(path, "file"), "must not contain a NUL character");
            m.primitive = Primitive::File;
            // Existence is the OBJ reader's to report, with the file's own name in the message.
            m.file = fs::path(p).is_absolute() ? fs::path(p) : base_dir / p;
            detail(j, path, m);
            return m;
        }
        const std::string kind = string(*prim, child(path, "primitive"));
        if (kind == "sphere") {
            check_keys(j, path, {"primitive", "segments", "rings", "tessellation", "target_error"}, "a sphere");
            m.primitive = Primitive::Sphere;
            opt_int(j, path, "segments", 3, kMaxSegments, m.segments);  // MeshSpec's defaults: 32 x 16
            opt_int(j, path, "rings", 2, kMaxSegments, m.rings);
        } else if (kind == "icosphere") {
            check_keys(j, path, {"primitive", "subdivisions", "tessellation", "target_error"}, "an icosphere");
            m.primitive = Primitive::Icosphere;
            m.subdivisions = 3;
            opt_int(j, path, "subdivisions", 0, kMaxIcoSubdivisions, m.subdivisions);
        } else if (kind == "torus") {
            check_keys(j, path, {"primitive", "major", "minor", "segments", "rings", "tessellation", "target_error"}, "a torus");
            m.primitive = Primitive::Torus;
            m.segments = 48;
            m.rings = 24;
            opt_number(j, path, "major", m.major);  // MeshSpec's defaults: 1 and 0.4
            opt_number(j, path, "minor", m.minor);
            opt_int(j, path, "segments", 3, kMaxSegments, m.segments);
            opt_int(j, path, "rings", 3, kMaxSegments, m.rings);
            if (!(m.major > 0)) fail(child(path, "major"), "must be > 0");
            if (!(m.minor > 0)) fail(child(path, "minor"), "must be > 0");
            // A tube wider than its ring self-intersects: a spindle torus, which is not what a test
            // shape should be.
            if (!(m.minor < m.major)) fail(child(path, "minor"), "must be less than major (" + num(m.major) + ")");
        } else if (kind == "cube") {
            check_keys(j, path, {"primitive"}, "a cube");
            m.primitive = Primitive::Cube;
        } else if (kind == "plane") {
            check_keys(j, path, {"primitive", "subdivisions"}, "a plane");
            m.primitive = Primitive::Plane;
            m.subdivisions = 8;
            opt_int(j, path, "subdivisions", 1, kMaxPlaneSubdivisions, m.subdivisions);
        } else {
            fail(child(path, "primitive"),
                 "unknown primitive " + quote_text(kind) + " (sphere, icosphere, torus, cube, plane)");
        }
        auto_tessellation(j, path, m);
        return m;
    }

    glm::dvec3 scale(const json& j, const std::string& path) const {
        if (j.is_number()) {
            const double s = number(j, path);
            if (std::fabs(s) < kMinLength) fail(path, "must not be zero (magnitude at least 1e-6)");
            return glm::dvec3(s);
        }
        if (!j.is_array()) fail(path, "must be a number or an array of 3 numbers");
        const glm::dvec3 s = vec3(j, path);
        for (int i = 0; i < 3; ++i)
            if (std::fabs(s[i]) < kMinLength)
                fail(element(path, static_cast<std::size_t>(i)), "must not be zero (magnitude at least 1e-6)");
        return s;
    }

    Material material(const json& j, const std::string& path) const {
        object(j, path);
        check_keys(j, path, {"ambient", "diffuse", "specular", "shininess"});
        Material m;
        opt_colour(j, path, "ambient", m.ambient);
        opt_colour(j, path, "diffuse", m.diffuse);
        opt_colour(j, path, "specular", m.specular);
        opt_number(j, path, "shininess", m.shininess);
        if (!(m.shininess > 0)) fail(child(path, "shininess"), "must be > 0");
        return m;
    }

    Object object_entry(const json& j, const std::string& path) const {
        object(j, path);
        check_keys(j, path, {"mesh", "translate", "rotate", "scale", "normals", "crease_angle", "material"});
        Object o = default_object();
        if (const json* m = find(j, "mesh")) o.mesh = mesh(*m, child(path, "mesh"));
        opt_vec3(j, path, "translate", o.translate);
        opt_vec3(j, path, "rotate", o.rotate);
        if (const json* s = find(j, "scale")) o.scale = scale(*s, child(path, "scale"));
        if (const json* n = find(j, "normals")) {
            const std::string mode = string(*n, child(path, "normals"));
            if (mode == "mesh") o.normals = NormalMode::Mesh;
            else if (mode == "angle") o.normals = NormalMode::Angle;
            else if (mode == "area") o.normals = NormalMode::Area;
            else if (mode == "uniform") o.normals = NormalMode::Uniform;
            else fail(child(path, "normals"), "unknown normal mode " + quote_text(mode) + " (mesh, angle, area, uniform)");
        }
        opt_number(j, path, "crease_angle", o.crease_angle);
        if (!(o.crease_angle >= 0 && o.crease_angle <= 180)) fail(child(path, "crease_angle"), "must be in [0, 180]");
        if (const json* m = find(j, "material")) o.material = material(*m, child(path, "material"));
        return o;
    }

    Scene scene(const json& root) const {
        if (!root.is_object()) fail("top level", "must be an object");
        check_keys(root, "", {"camera", "background", "shading", "lights", "objects"});
        Scene s;
        if (const json* c = find(root, "camera")) s.camera = camera(*c, "camera");
        opt_colour(root, "", "background", s.background);
        if (const json* sh = find(root, "shading")) {
            const std::string v = string(*sh, "shading");
            if (!parse_shading(v, s.shading))
                fail("shading", "unknown shading " + quote_text(v) + " (flat, gouraud, phong, blinn-phong)");
        }
        // Absent means the defaults; an explicit [] means none (a black or background-only image).
        if (const json* ls = find(root, "lights")) {
            if (!ls->is_array()) fail("lights", "must be an array");
            if (ls->size() > static_cast<std::size_t>(kMaxLights))
                fail("lights", "too many lights: at most " + std::to_string(kMaxLights));
            for (std::size_t i = 0; i < ls->size(); ++i) s.lights.push_back(light((*ls)[i], element("lights", i)));
        } else {
            s.lights.push_back(Light{});
        }
        if (const json* os = find(root, "objects")) {
            if (!os->is_array()) fail("objects", "must be an array");
            for (std::size_t i = 0; i < os->size(); ++i)
                s.objects.push_back(object_entry((*os)[i], element("objects", i)));
        } else {
            s.objects.push_back(default_object());
        }
        return s;
    }
};

} // namespace

Scene parse_scene(const std::string& text, const std::string& name, const fs::path& base_dir) {
    return Reader{name, base_dir}.scene(parse_json_text(text, name));
}

Scene load_scene(const fs::path& path) {
    const std::string name = path.string();
    // Opening a directory succeeds on Linux and then fails on read, so ask first.
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(name + ": cannot read file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(name + ": cannot read file");
    // Read in chunks with a cap rather than by file size, so that a pipe or /dev/zero also ends.
    std::string text;
    char buf[1 << 16];
    for (;;) {
        in.read(buf, sizeof buf);
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxSceneBytes) throw InputError(name + ": too large for a scene file (over 16 MiB)");
        if (!in) break;
    }
    if (in.bad()) throw InputError(name + ": cannot read file");
    return parse_scene(text, name, path.parent_path());
}

Scene default_scene() {
    // One definition of the defaults: the reader's. An empty file and no file give the same scene.
    return parse_scene("{}", "default scene", {});
}

} // namespace shadelab
