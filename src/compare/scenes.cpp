#include "compare/scenes.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <cmath>
#include <fstream>
#include <map>

#include "compare/reference.h"
#include "mesh/normals.h"
#include "mesh/obj.h"
#include "mesh/primitives.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"

namespace shadelab {
namespace {

// The OBJ of the built-in set: an icosphere of 1280 triangles without normals, so that the reader averages
// them, and its level of detail runs from 1280 triangles down to 20.
std::string icosphere_obj() {
    const Mesh m = make_icosphere(3);
    std::string text = "# icosphere of radius 1 (1280 triangles), counter-clockwise faces, no normals\n";
    char line[96];
    for (const glm::vec3& p : m.positions) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
        text += line;
    }
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        std::snprintf(line, sizeof line, "f %u %u %u\n", m.indices[t] + 1, m.indices[t + 1] + 1, m.indices[t + 2] + 1);
        text += line;
    }
    return text;
}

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

namespace {

// Reads every mesh from a file in `scene` once and simplifies it to each share of `details`.
void make_chains(SweepScene& scene, std::vector<double> details) {
    std::sort(details.begin(), details.end(), std::greater<>());
    if (details.empty() || details.front() != 1.0) details.insert(details.begin(), 1.0);  // the reference
    for (const Object& o : scene.scene.objects)
        scene.chains.push_back(o.mesh.primitive == Primitive::File ? std::make_shared<const LodChain>(build_lod_chain(load_obj(o.mesh.file), details))
                                                                   : nullptr);
}

// An OBJ given alone as a scene: framed as `render` frames it.
Scene framed_obj(const std::filesystem::path& obj) { return prepare_obj(obj).scene; }

} // namespace

std::vector<SweepScene> builtin_scenes(const std::filesystem::path& work_dir, const std::vector<double>& details) {
    std::vector<SweepScene> out;
    for (const Builtin& b : kBuiltins)
        out.push_back({b.name, parse_scene(b.json, std::string(b.name) + ".json", "."), b.purpose, {}, {}});
    std::filesystem::create_directories(work_dir);
    const std::filesystem::path obj = work_dir / "icosphere.obj";
    write_file(obj, icosphere_obj());
    SweepScene s;
    s.name = "obj-icosphere";
    s.scene = framed_obj(obj);
    s.purpose = "an OBJ mesh without normals (an icosphere of 1280 triangles): its axis is its level of detail, its reference the mesh as authored";
    out.push_back(s);
    for (SweepScene& scene : out) {
        scene.source = "built-in scene " + scene.name;
        make_chains(scene, details);
    }
    return out;
}

SweepScene load_sweep_scene(const std::string& path, const std::vector<double>& details) {
    const std::filesystem::path p(path);
    SweepScene s;
    for (char c : p.stem().string()) s.name += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '-';
    if (is_obj_path(p)) {
        s.scene = framed_obj(p);
    } else {
        s.scene = load_scene(p);
        // Nothing drawn is nothing compared: every configuration would "meet" any target.
        if (s.scene.objects.empty()) throw InputError(path + ": no objects to compare");
    }
    s.purpose = "user scene " + path;
    s.source = path;
    try {
        make_chains(s, details);
    } catch (const InputError& e) {
        if (is_obj_path(p)) throw;
        throw InputError(path + ": " + e.what());
    }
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

} // namespace

bool has_primitives(const SweepScene& s) {
    return std::any_of(s.scene.objects.begin(), s.scene.objects.end(), [](const Object& o) { return o.mesh.primitive != Primitive::File; });
}

bool has_files(const SweepScene& s) {
    return std::any_of(s.scene.objects.begin(), s.scene.objects.end(), [](const Object& o) { return o.mesh.primitive == Primitive::File; });
}

std::vector<Level> sweep_levels(const SweepScene& scene, std::vector<int> tessellations, std::vector<double> details,
                                std::vector<double>* skipped) {
    std::sort(tessellations.begin(), tessellations.end());
    std::sort(details.begin(), details.end());
    if (has_files(scene)) {
        // A share that the simplifier stopped short of is no step: its chain has no such level.
        std::vector<double> reached;
        for (double d : details) {
            const bool everywhere = std::all_of(scene.chains.begin(), scene.chains.end(), [d](const std::shared_ptr<const LodChain>& c) {
                return !c || std::any_of(c->levels.begin(), c->levels.end(), [d](const LodLevel& l) { return l.share == d; });
            });
            if (everywhere)
                reached.push_back(d);
            else if (skipped)
                skipped->push_back(d);
        }
        details = std::move(reached);
    }
    std::vector<Level> out;
    if (!has_files(scene)) {
        for (int t : tessellations) out.push_back({t, 1.0});
    } else if (!has_primitives(scene)) {
        for (double d : details) out.push_back({tessellations.empty() ? 8 : tessellations.back(), d});
    } else if (!tessellations.empty() && !details.empty()) {
        const size_t n = std::max(tessellations.size(), details.size());
        for (size_t i = 0; i < n; ++i)
            out.push_back({tessellations[std::min(i, tessellations.size() - 1)], details[std::min(i, details.size() - 1)]});
    }
    return out;
}

std::string level_text(const SweepScene& scene, const Level& level) {
    std::string out;
    if (has_primitives(scene)) out = "tessellation " + std::to_string(level.tessellation);
    if (has_files(scene)) out += (out.empty() ? "" : ", ") + std::string("detail ") + share_text(level.detail);
    return out;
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

PreparedScene prepare_at_level(const SweepScene& s, const Level& level, int view_height) {
    Scene scene = s.scene;
    for (Object& o : scene.objects) {
        MeshSpec& m = o.mesh;
        if (m.primitive == Primitive::File) {
            m.detail = level.detail;
            m.auto_detail = false;
            continue;
        }
        m.auto_tessellation = false;
        m.segments = std::max(3, level.tessellation);
        m.rings = std::max(m.primitive == Primitive::Torus ? 3 : 2, level.tessellation / 2);
        if (m.primitive == Primitive::Icosphere)
            m.subdivisions = std::clamp(int(std::lround(std::log2(std::max(1.0, level.tessellation / 8.0)))) + 1, 0, 6);
        if (m.primitive == Primitive::Plane) m.subdivisions = k_of(level.tessellation);
    }
    PrepareOptions options;
    options.chains = s.chains;
    options.view_height = view_height;
    PreparedScene p = prepare_scene(scene, options);
    for (size_t i = 0; i < p.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (o.mesh.primitive != Primitive::Cube) continue;
        Mesh& mesh = p.objects[i].mesh;
        mesh = subdivide(mesh, k_of(level.tessellation));
        // A cube's averaged normals belong to the split mesh, as a finely built cube would have them.
        if (o.normals != NormalMode::Mesh) compute_vertex_normals(mesh, o.normals, o.crease_angle);
    }
    return p;
}

bool analytic(const SweepScene& s) { return has_analytic_form(s.scene); }

} // namespace shadelab
