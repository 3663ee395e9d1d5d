#include "render/prepare.h"

#include <cctype>

#include <glm/gtc/matrix_transform.hpp>

#include "mesh/normals.h"
#include "mesh/obj.h"
#include "mesh/optimize.h"
#include "mesh/primitives.h"
#include "render/scene_bounds.h"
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

} // namespace

glm::dmat4 model_matrix(const Object& o) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), o.translate);
    m = glm::rotate(m, glm::radians(o.rotate.z), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(o.rotate.y), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(o.rotate.x), glm::dvec3(1, 0, 0));
    return glm::scale(m, o.scale);
}

glm::dmat3 normal_matrix(const glm::dmat4& model) {
    return glm::transpose(glm::inverse(glm::dmat3(model)));
}

glm::dmat4 view_matrix(const Camera& c) {
    return glm::lookAt(c.eye, c.target, c.up);
}

glm::dmat4 projection_matrix(const Camera& c, double aspect) {
    glm::dmat4 p = glm::perspective(glm::radians(c.fov_y), aspect, c.near, c.far);
    p[1][1] = -p[1][1];  // Vulkan's framebuffer Y points down
    return p;
}

PreparedScene prepare_scene(const Scene& scene, const PrepareOptions& options) {
    PreparedScene out;
    out.scene = scene;
    const auto place = [&](size_t i) { return (options.source.empty() ? "" : options.source + ": ") + "objects[" + std::to_string(i) + "]"; };
    const auto past_limit = [&](size_t i) {
        return InputError(place(i) + ": the scene's meshes pass " + std::to_string(static_cast<long long>(options.max_vertices)) +
                          " vertices in all here (a scene may hold as many as one mesh may)");
    };
    // Each mesh is held to kMaxMeshVertices where it is built; the scene is held to it in all, counted
    // before any mesh is built: a primitive from its parameters, an OBJ file by reading it (its mesh is
    // kept for the build). A 4 MB file of 300,000 default spheres would be refused at the 16,636th.
    std::vector<Mesh> read(scene.objects.size());
    double vertices = 0;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const MeshSpec& spec = scene.objects[i].mesh;
        if (spec.primitive == Primitive::File) {
            try {
                read[i] = build_mesh(spec);
            } catch (const InputError& e) {
                // An OBJ's own message names the OBJ; the scene that asked for it, and where, come first.
                if (options.source.empty()) throw;
                throw InputError(place(i) + ".mesh.file: " + e.what());
            }
            vertices += double(read[i].positions.size());
        } else {
            vertices += primitive_vertex_count(spec);
        }
        if (vertices > options.max_vertices) throw past_limit(i);
    }
    // Normals split vertices at creases (up to one copy per face that meets there), so the meshes as
    // drawn are held to the limit too.
    vertices = 0;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        PreparedObject p;
        p.mesh = o.mesh.primitive == Primitive::File ? std::move(read[i]) : build_mesh(o.mesh);
        // A file without normals gets the default averaging; otherwise the scene's choice.
        if (o.normals != NormalMode::Mesh)
            compute_vertex_normals(p.mesh, o.normals, o.crease_angle);
        else if (p.mesh.normals.empty())
            compute_vertex_normals(p.mesh, NormalMode::Angle, o.crease_angle);
        vertices += double(p.mesh.positions.size());
        if (vertices > options.max_vertices) throw past_limit(i);
        if (options.optimize_meshes) optimize_mesh(p.mesh);
        p.model = model_matrix(o);
        // Held to the scene reader's bounds on lengths in world space, as an OBJ framed alone is: the
        // shader's float lengths of a mesh 1e-20 across at scale 1e6 underflow (ambient light only).
        if (options.check_world_radius) {
            const double radius = world_radius(p.mesh, p.model);
            if (!(radius >= kMinLength && radius <= kMaxMagnitude))
                throw InputError(place(i) + ": its bounding sphere in world space has radius " + num(radius) +
                                 ", outside 1e-6 to 1e6 (its mesh's size times its scale)");
        }
        p.normal_matrix = normal_matrix(p.model);
        p.mirrored = glm::determinant(glm::dmat3(p.model)) < 0.0;
        p.material = o.material;
        out.objects.push_back(std::move(p));
    }
    return out;
}

} // namespace shadelab

namespace shadelab {

PreparedScene prepare_obj(const std::filesystem::path& obj, const PrepareOptions& options) {
    Scene scene;
    scene.lights.push_back(Light{});
    Object object;
    object.mesh.primitive = Primitive::File;
    object.mesh.file = obj;
    scene.objects.push_back(object);
    PrepareOptions own = options;
    own.check_world_radius = false;  // held to the same bounds below, with the framing's own message
    PreparedScene prepared = prepare_scene(scene, own);

    // Bounding sphere: the box's centre and the farthest vertex from it.
    const Mesh& mesh = prepared.objects[0].mesh;
    glm::dvec3 lo(mesh.positions[0]), hi(mesh.positions[0]);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 center = 0.5 * (lo + hi);
    double radius = 0;
    for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(glm::dvec3(p) - center));
    if (radius <= 0) radius = 1;
    // The framed scene keeps to the scene reader's bounds on lengths (1e-6 to 1e6): the camera and light
    // sit a few radii out, and the shader's float lengths of a mesh 1e-20 across underflowed to 0 (ambient
    // light only, or black), of one 1e20 across overflowed.
    if (!(radius >= kMinLength && radius <= kMaxMagnitude))
        throw InputError(obj.string() + ": its bounding sphere's radius is " + num(radius) +
                         ", outside 1e-6 to 1e6, so it cannot be framed alone: give it a scale in a scene file");

    Camera& cam = prepared.scene.camera;
    const double distance = radius / std::sin(glm::radians(cam.fov_y) / 2.0) * 1.05;
    cam.target = center;
    cam.eye = center + glm::dvec3(0, 0, distance);
    cam.near = std::max(distance - 2.0 * radius, distance * 1e-3);
    cam.far = distance + 2.0 * radius;
    prepared.scene.lights[0].position = cam.eye + glm::dvec3(radius, radius, 0);
    return prepared;
}

bool is_obj_path(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj";
}

PreparedScene load_prepared(const std::string& path) {
    if (path.empty()) return prepare_scene(default_scene());
    if (is_obj_path(path)) return prepare_obj(path);
    PrepareOptions options;
    options.source = path;
    return prepare_scene(load_scene(path), options);
}

} // namespace shadelab
