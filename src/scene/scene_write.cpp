#include "scene/scene_write.h"

#include <nlohmann/json.hpp>

#include "util/files.h"

namespace shadelab {
namespace {

using json = nlohmann::json;

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

const char* light_type(LightType t) { return t == LightType::Directional ? "directional" : "point"; }

const char* normal_mode(NormalMode m) {
    switch (m) {
    case NormalMode::Mesh: return "mesh";
    case NormalMode::Angle: return "angle";
    case NormalMode::Area: return "area";
    case NormalMode::Uniform: return "uniform";
    }
    return "mesh";
}

json counts(const MeshSpec& m) {
    switch (m.primitive) {
    case Primitive::Sphere: return {{"primitive", "sphere"}, {"segments", m.segments}, {"rings", m.rings}};
    case Primitive::Icosphere: return {{"primitive", "icosphere"}, {"subdivisions", m.subdivisions}};
    case Primitive::Torus:
        return {{"primitive", "torus"}, {"major", m.major}, {"minor", m.minor}, {"segments", m.segments}, {"rings", m.rings}};
    case Primitive::Cube: return {{"primitive", "cube"}};
    case Primitive::Plane: return {{"primitive", "plane"}, {"subdivisions", m.subdivisions}};
    case Primitive::File: return {{"file", std::filesystem::absolute(m.file).lexically_normal().string()}};
    }
    return {};
}

// "tessellation": "auto" is kept as such, so that a saved scene still adapts when it is rendered.
json mesh(const MeshSpec& m) {
    json j = counts(m);
    if (m.auto_tessellation) {
        for (const char* key : {"segments", "rings", "subdivisions"}) j.erase(key);
        j["tessellation"] = "auto";
        j["target_error"] = m.target_error;
    }
    if (m.primitive == Primitive::File && m.auto_detail) {
        j["detail"] = "auto";
        j["max_error_px"] = m.max_error_px;
    } else if (m.primitive == Primitive::File && m.detail < 1.0) {
        j["detail"] = m.detail;
    }
    return j;
}

// nlohmann's pretty print puts every number of an array on its own line; a scene file is read and
// edited by people, so arrays of numbers go on one line, as in scenes/default.json.
std::string one_line_arrays(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '[') {
            const size_t end = text.find_first_of("[]{}\"", i + 1);
            if (end != std::string::npos && text[end] == ']') {
                out += '[';
                bool space = false;
                for (size_t k = i + 1; k < end; ++k) {
                    const char c = text[k];
                    if (c == ' ' || c == '\n') {
                        space = true;
                        continue;
                    }
                    if (space && out.back() == ',') out += ' ';
                    space = false;
                    out += c;
                }
                out += ']';
                i = end;
                continue;
            }
        }
        out += text[i];
    }
    return out;
}

} // namespace

std::string scene_to_json(const Scene& s) {
    json root;
    root["camera"] = {{"eye", vec(s.camera.eye)},       {"target", vec(s.camera.target)}, {"up", vec(s.camera.up)},
                      {"fov_y", s.camera.fov_y},        {"near", s.camera.near},          {"far", s.camera.far}};
    root["background"] = vec(s.background);
    root["shading"] = to_string(s.shading);
    root["lights"] = json::array();
    for (const Light& l : s.lights) {
        json j = {{"type", light_type(l.type)}};
        if (l.type == LightType::Point) j["position"] = vec(l.position);
        else j["direction"] = vec(l.direction);
        j["ambient"] = vec(l.ambient);
        j["diffuse"] = vec(l.diffuse);
        j["specular"] = vec(l.specular);
        root["lights"].push_back(j);
    }
    root["objects"] = json::array();
    for (const Object& o : s.objects) {
        root["objects"].push_back({{"mesh", mesh(o.mesh)},
                                   {"translate", vec(o.translate)},
                                   {"rotate", vec(o.rotate)},
                                   {"scale", vec(o.scale)},
                                   {"normals", normal_mode(o.normals)},
                                   {"crease_angle", o.crease_angle},
                                   {"material",
                                    {{"ambient", vec(o.material.ambient)},
                                     {"diffuse", vec(o.material.diffuse)},
                                     {"specular", vec(o.material.specular)},
                                     {"shininess", o.material.shininess}}}});
    }
    // nlohmann writes doubles with enough digits to read back exactly.
    return one_line_arrays(root.dump(2)) + "\n";
}

void write_scene(const std::filesystem::path& path, const Scene& scene) { write_file(path, scene_to_json(scene)); }

} // namespace shadelab
