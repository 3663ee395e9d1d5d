#include "compare/scenes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "compare/reference.h"
#include "mesh/normals.h"
#include "mesh/primitives.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"

namespace shadelab {
namespace {

// The OBJ of the built-in set: an icosahedron without normals, so that the reader averages them and
// the smooth shading of 20 flat faces is all interpolation.
constexpr const char* kIcosahedronObj = R"(# icosahedron of radius 1, counter-clockwise faces, no normals
v -0.525731 0.850651 0
v 0.525731 0.850651 0
v -0.525731 -0.850651 0
v 0.525731 -0.850651 0
v 0 -0.525731 0.850651
v 0 0.525731 0.850651
v 0 -0.525731 -0.850651
v 0 0.525731 -0.850651
v 0.850651 0 -0.525731
v 0.850651 0 0.525731
v -0.850651 0 -0.525731
v -0.850651 0 0.525731
f 1 12 6
f 1 6 2
f 1 2 8
f 1 8 11
f 1 11 12
f 2 6 10
f 6 12 5
f 12 11 3
f 11 8 7
f 8 2 9
f 4 10 5
f 4 5 3
f 4 3 7
f 4 7 9
f 4 9 10
f 5 10 6
f 3 5 12
f 7 3 11
f 9 7 8
f 10 9 2
)";

struct Builtin {
    const char* name;
    const char* purpose;
    const char* json;
};

const Builtin kBuiltins[] = {
    {"highlight", "a tight highlight (shininess 100) that falls between the vertices of a coarse mesh: Gouraud loses it",
     R"({"lights": [{"position": [1.89, 1.96, 2.78]}],
         "objects": [{"mesh": {"primitive": "sphere"}, "material": {"shininess": 100}}]})"},
    {"grazing", "a sphere lit from the side, at grazing angles: the terminator and a highlight near the silhouette",
     R"({"lights": [{"position": [4, 0.6, 0.4]}],
         "objects": [{"mesh": {"primitive": "sphere"}, "material": {"shininess": 30}}]})"},
    {"ellipsoid", "a rotated ellipsoid (scale [2,1,0.5]): normals need the inverse transpose",
     R"({"camera": {"eye": [0, 0, 5]}, "lights": [{"position": [3, 3, 4]}],
         "objects": [{"mesh": {"primitive": "sphere"}, "scale": [2, 1, 0.5], "rotate": [20, 30, 0],
                      "material": {"shininess": 60}}]})"},
    {"torus", "a torus: saddle regions where curvature changes sign",
     R"({"camera": {"eye": [0, 2, 3]}, "lights": [{"position": [2, 3, 2]}],
         "objects": [{"mesh": {"primitive": "torus"}, "rotate": [10, 0, 20], "material": {"shininess": 60}}]})"},
    {"cube-averaged", "a cube with averaged normals: the faces are flat, but the shading bends at every edge",
     R"({"camera": {"eye": [0, 0, 4.5]}, "lights": [{"position": [2, 3, 4]}],
         "objects": [{"mesh": {"primitive": "cube"}, "rotate": [30, 40, 0], "normals": "angle",
                      "material": {"shininess": 40}}]})"},
    {"cube-creased", "the same cube with creased normals (crease_angle 30): one normal per face, as the surface has",
     R"({"camera": {"eye": [0, 0, 4.5]}, "lights": [{"position": [2, 3, 4]}],
         "objects": [{"mesh": {"primitive": "cube"}, "rotate": [30, 40, 0], "normals": "angle", "crease_angle": 30,
                      "material": {"shininess": 40}}]})"},
};

int k_of(int level) { return std::max(1, level / 8); }

} // namespace

std::vector<SweepScene> builtin_scenes(const std::filesystem::path& work_dir) {
    std::vector<SweepScene> out;
    for (const Builtin& b : kBuiltins)
        out.push_back({b.name, parse_scene(b.json, std::string(b.name) + ".json", "."), {}, b.purpose, {}});
    std::filesystem::create_directories(work_dir);
    const std::filesystem::path obj = work_dir / "icosahedron.obj";
    write_file(obj, kIcosahedronObj);
    SweepScene s;
    s.name = "obj-icosahedron";
    s.obj = obj;
    s.purpose = "an OBJ mesh (an icosahedron with averaged normals): no analytic form, so the reference is phong, finer";
    out.push_back(s);
    for (SweepScene& scene : out) scene.source = "built-in scene " + scene.name;
    return out;
}

SweepScene load_sweep_scene(const std::string& path) {
    const std::filesystem::path p(path);
    SweepScene s;
    for (char c : p.stem().string()) s.name += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '-';
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj") {
        prepare_obj(p);  // reads it once here, so that a bad file fails before the sweep starts
        s.obj = p;
    } else {
        s.scene = load_scene(p);
        // Nothing drawn is nothing compared: every configuration would "meet" any target.
        if (s.scene.objects.empty()) throw InputError(path + ": no objects to compare");
    }
    s.purpose = "user scene " + path;
    s.source = path;
    return s;
}

std::vector<int> geometric_levels(int coarse, int fine, int count) {
    std::vector<int> out;
    for (int i = 0; i < count; ++i) {
        const double t = count == 1 ? 0.0 : double(i) / double(count - 1);
        const int level = int(std::lround(coarse * std::pow(double(fine) / coarse, t)));
        if (out.empty() || level != out.back()) out.push_back(level);
    }
    return out;
}

namespace {

// subdivide() makes (k + 1)(k + 2) / 2 vertices for each triangle, sharing none between triangles.
void require_split(const Mesh& mesh, int k) {
    const double vertices = double(mesh.triangle_count()) * (k + 1.0) * (k + 2.0) / 2.0;
    if (vertices <= kMaxMeshVertices) return;
    throw InputError(std::to_string(mesh.triangle_count()) + " triangles, each split into " + std::to_string(k) + "x" +
                     std::to_string(k) + ", would make " + std::to_string(static_cast<long long>(vertices)) + " vertices, at most " +
                     std::to_string(static_cast<long long>(kMaxMeshVertices)));
}

// The objects prepare_at_level splits: cubes and OBJ meshes.
bool is_split(const SweepScene& s, size_t object) {
    if (!s.obj.empty()) return true;
    const Primitive p = s.scene.objects[object].mesh.primitive;
    return p == Primitive::Cube || p == Primitive::File;
}

} // namespace

void check_split(const SweepScene& scene, int level) {
    if (k_of(level) <= 1) return;
    const PreparedScene coarse = prepare_at_level(scene, 8);  // nothing split yet
    for (size_t i = 0; i < coarse.objects.size(); ++i) {
        if (!is_split(scene, i)) continue;
        try {
            require_split(coarse.objects[i].mesh, k_of(level));
        } catch (const InputError& e) {
            throw InputError(scene.source + " at tessellation " + std::to_string(level) + ": " + e.what());
        }
    }
}

Mesh subdivide(const Mesh& mesh, int k) {
    if (k <= 1) return mesh;
    require_split(mesh, k);
    Mesh out;
    const bool normals = !mesh.normals.empty();
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        // Row i from corner a toward c, column j toward b; vertex (i, j) has weights ((k-i-j), j, i) / k.
        const uint32_t base = uint32_t(out.positions.size());
        auto index = [&](int i, int j) { return base + uint32_t(i * (k + 1) - i * (i - 1) / 2 + j); };
        for (int i = 0; i <= k; ++i)
            for (int j = 0; j <= k - i; ++j) {
                const float wa = float(k - i - j) / float(k), wb = float(j) / float(k), wc = float(i) / float(k);
                out.positions.push_back(wa * mesh.positions[a] + wb * mesh.positions[b] + wc * mesh.positions[c]);
                if (normals) {
                    const glm::vec3 n = wa * mesh.normals[a] + wb * mesh.normals[b] + wc * mesh.normals[c];
                    const float len = glm::length(n);
                    out.normals.push_back(len > 0 ? n / len : mesh.normals[a]);
                }
            }
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k - i; ++j) {
                out.indices.insert(out.indices.end(), {index(i, j), index(i, j + 1), index(i + 1, j)});
                if (j + 1 < k - i) out.indices.insert(out.indices.end(), {index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)});
            }
    }
    return out;
}

PreparedScene prepare_at_level(const SweepScene& s, int level) {
    if (!s.obj.empty()) {
        PreparedScene p = prepare_obj(s.obj);
        for (PreparedObject& o : p.objects) o.mesh = subdivide(o.mesh, k_of(level));
        return p;
    }
    Scene scene = s.scene;
    for (Object& o : scene.objects) {
        MeshSpec& m = o.mesh;
        m.segments = std::max(3, level);
        m.rings = std::max(m.primitive == Primitive::Torus ? 3 : 2, level / 2);
        if (m.primitive == Primitive::Icosphere)
            m.subdivisions = std::clamp(int(std::lround(std::log2(std::max(1.0, level / 8.0)))) + 1, 0, 6);
        if (m.primitive == Primitive::Plane) m.subdivisions = k_of(level);
    }
    PreparedScene p = prepare_scene(scene);
    for (size_t i = 0; i < p.objects.size(); ++i) {
        if (!is_split(s, i)) continue;
        const Object& o = scene.objects[i];
        Mesh& mesh = p.objects[i].mesh;
        mesh = subdivide(mesh, k_of(level));
        // A cube's averaged normals belong to the split mesh, as a finely built cube would have them; an
        // OBJ's stay interpolated from its own vertices (averaging the split, flat faces would undo them).
        if (o.mesh.primitive == Primitive::Cube && o.normals != NormalMode::Mesh)
            compute_vertex_normals(mesh, o.normals, o.crease_angle);
    }
    return p;
}

bool analytic(const SweepScene& s) { return s.obj.empty() && has_analytic_form(s.scene); }

} // namespace shadelab
