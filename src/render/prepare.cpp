#include "render/prepare.h"

#include <cctype>

#include "mesh/bounds.h"
#include "mesh/lod.h"
#include "mesh/normals.h"
#include "mesh/obj.h"
#include "mesh/optimize.h"
#include "mesh/primitives.h"
#include "render/auto_detail.h"
#include "scene/json_text.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace shadelab {
namespace {

Mesh build_mesh(const MeshSpec& spec) {
    switch (spec.primitive) {
    case Primitive::Sphere: return make_sphere(spec.segments, spec.rings);
    case Primitive::Icosphere: return make_icosphere(spec.subdivisions);
    case Primitive::Torus: return make_torus(spec.major, spec.minor, spec.segments, spec.rings);
    case Primitive::Cube: return make_cube();
    case Primitive::Plane: return make_plane(spec.subdivisions);
    case Primitive::File: return load_obj(spec.file);
    }
    return {};
}

// A mesh from a file at the level of detail its spec asks for: the authored mesh from `chain` where one
// is given (else read), the level from it where it has that share (else simplified here), and for
// "auto" the level auto_detail_level picks from it (or, without a chain, auto_detail_simplified).
Mesh file_mesh(const Object& o, const Camera& camera, const PrepareOptions& options, std::shared_ptr<const LodChain> chain,
               PreparedObject& p) {
    const MeshSpec& spec = o.mesh;
    Mesh authored = chain ? chain->levels.front().mesh : load_obj(spec.file);
    p.detail.authored_triangles = p.detail.triangles = authored.triangle_count();
    const bool automatic = spec.auto_detail && options.view_height > 0;
    if (!automatic && spec.detail >= 1.0) {
        p.lod = std::move(chain);
        return authored;
    }
    const BoundingSphere bounds = bounding_sphere(authored);
    LodLevel made;
    const LodLevel* level = nullptr;
    if (automatic && chain) {
        level = &chain->levels[auto_detail_level(*chain, bounds, o, camera, options.view_height, spec.max_error_px)];
    } else if (automatic) {
        made = auto_detail_simplified(authored, bounds, o, camera, options.view_height, spec.max_error_px);
        level = &made;
    } else {
        if (chain)
            for (const LodLevel& l : chain->levels)
                if (l.share == spec.detail) level = &l;
        if (!level) {
            made = simplify_to(authored, spec.detail);
            level = &made;
        }
    }
    p.detail.share = level->share;
    p.detail.triangles = level->mesh.triangle_count();
    p.detail.error = level->error;
    p.detail.sloppy = level->sloppy;
    if (options.view_height > 0) p.detail.error_px = error_px(level->error, bounds, o, camera, options.view_height);
    Mesh mesh = level == &made ? std::move(made.mesh) : level->mesh;
    p.lod = std::move(chain);
    return mesh;
}

} // namespace

std::vector<std::shared_ptr<const LodChain>> chains_of(const PreparedScene& scene) {
    std::vector<std::shared_ptr<const LodChain>> out;
    for (const PreparedObject& o : scene.objects) out.push_back(o.lod);
    return out;
}

PreparedScene prepare_scene(const Scene& scene, const PrepareOptions& options) {
    PreparedScene out;
    out.scene = scene;
    double vertices = 0;
    for (const Object& o : scene.objects) {
        PreparedObject p;
        try {
            const size_t i = out.objects.size();
            if (o.mesh.primitive == Primitive::File)
                p.mesh = file_mesh(o, scene.camera, options, i < options.chains.size() ? options.chains[i] : nullptr, p);
            else
                p.mesh = build_mesh(o.mesh);
        } catch (const InputError& e) {
            // An OBJ's own message names the OBJ; the scene that asked for it, and where, come first.
            if (options.source.empty() || o.mesh.primitive != Primitive::File) throw;
            throw InputError(options.source + ": objects[" + std::to_string(out.objects.size()) + "].mesh.file: " + e.what());
        }
        // Each mesh is held to kMaxMeshVertices where it is built; the scene is held to it in all, checked
        // as it grows, so that a small file of many objects is refused before its meshes fill the memory.
        vertices += double(p.mesh.positions.size());
        if (vertices > options.max_vertices)
            throw InputError((options.source.empty() ? "" : options.source + ": ") + "objects[" + std::to_string(out.objects.size()) +
                             "]: the scene's meshes pass " + std::to_string(static_cast<long long>(options.max_vertices)) +
                             " vertices in all here (a scene may hold as many as one mesh may)");
        // A file without normals gets the default averaging; otherwise the scene's choice.
        if (o.normals != NormalMode::Mesh)
            compute_vertex_normals(p.mesh, o.normals, o.crease_angle);
        else if (p.mesh.normals.empty())
            compute_vertex_normals(p.mesh, NormalMode::Angle, o.crease_angle);
        if (options.optimize_meshes) optimize_mesh(p.mesh);
        p.model = model_matrix(o);
        p.normal_matrix = normal_matrix(p.model);
        p.mirrored = glm::determinant(glm::dmat3(p.model)) < 0.0;
        p.material = o.material;
        out.objects.push_back(std::move(p));
    }
    return out;
}

} // namespace shadelab

namespace shadelab {
namespace {

// Where an OBJ framed alone is seen from: the unit vector from its centre towards the eye, and the
// camera's up.
struct View {
    glm::dvec3 toward_eye;
    glm::dvec3 up;
};

// A view sees, of each face, its area projected along the view, if the face's winding faces the eye
// (back faces are culled): of a face with area vector a (its normal times its area), max(0, a . d) from
// direction d. The view from +Z (down -Z) is kept unless it sees less than kLeastShareSeen of what the
// best of the six axis directions sees, as a model seen edge-on or from behind does; then the best is
// taken, the first of equals in the order +Z, -Z, +X, -X, +Y, -Y. Up is +Y, except seen along Y,
// where it is -Z from above and +Z from below (so +X is to the right either way).
constexpr double kLeastShareSeen = 0.1;

View choose_view(const Mesh& mesh) {
    glm::dvec3 seen_from_plus(0), seen_from_minus(0);  // per axis
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::dvec3 a(mesh.positions[mesh.indices[i]]), b(mesh.positions[mesh.indices[i + 1]]), c(mesh.positions[mesh.indices[i + 2]]);
        const glm::dvec3 area = 0.5 * glm::cross(b - a, c - a);
        seen_from_plus += glm::max(area, 0.0);
        seen_from_minus -= glm::min(area, 0.0);
    }
    const View views[] = {{{0, 0, 1}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}},
                          {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, -1}}, {{0, -1, 0}, {0, 0, 1}}};
    const double seen[] = {seen_from_plus.z, seen_from_minus.z, seen_from_plus.x, seen_from_minus.x, seen_from_plus.y, seen_from_minus.y};
    size_t best = 0;
    for (size_t i = 1; i < 6; ++i)
        if (seen[i] > seen[best]) best = i;
    return seen[0] < kLeastShareSeen * seen[best] ? views[best] : views[0];
}

} // namespace

PreparedScene prepare_obj(const std::filesystem::path& obj, const PrepareOptions& options) {
    Scene scene;
    scene.lights.push_back(Light{});
    Object object;
    object.mesh.primitive = Primitive::File;
    object.mesh.file = obj;
    scene.objects.push_back(object);
    PreparedScene prepared = prepare_scene(scene, options);

    const Mesh& mesh = prepared.objects[0].mesh;
    const BoundingSphere bounds = bounding_sphere(mesh);
    const glm::dvec3 center = bounds.center;
    const double radius = bounds.radius > 0 ? bounds.radius : 1.0;
    // The framed scene keeps to the scene reader's bounds on lengths (1e-6 to 1e6): the camera and light
    // sit a few radii out, and the shader's float lengths of a mesh 1e-20 across underflowed to 0 (ambient
    // light only, or black), of one 1e20 across overflowed.
    if (!(radius >= kMinLength && radius <= kMaxMagnitude))
        throw InputError(obj.string() + ": its bounding sphere's radius is " + num(radius) +
                         ", outside 1e-6 to 1e6, so it cannot be framed alone: give it a scale in a scene file");

    Camera& cam = prepared.scene.camera;
    const View view = choose_view(mesh);
    const double distance = radius / std::sin(glm::radians(cam.fov_y) / 2.0) * 1.05;
    cam.target = center;
    cam.eye = center + distance * view.toward_eye;
    cam.up = view.up;
    cam.near = std::max(distance - 2.0 * radius, distance * 1e-3);
    cam.far = distance + 2.0 * radius;
    const glm::dvec3 right = glm::cross(-view.toward_eye, view.up);
    prepared.scene.lights[0].position = cam.eye + radius * (right + view.up);
    return prepared;
}

bool is_obj_path(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj";
}

PreparedScene load_prepared(const std::string& path, PrepareOptions options) {
    if (path.empty()) return prepare_scene(default_scene(), options);
    if (is_obj_path(path)) return prepare_obj(path, options);
    options.source = path;
    return prepare_scene(load_scene(path), options);
}

} // namespace shadelab
