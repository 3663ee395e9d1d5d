// Turns a scene description into what both renderers (the GPU and the CPU oracle) draw: meshes with
// normals, and the model, normal, view and projection matrices, all computed once in double precision.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"
#include "mesh/primitives.h"
#include "scene/scene.h"

namespace shadelab {

struct PreparedObject {
    Mesh mesh;                // object space, normals filled in
    glm::dmat4 model{1.0};
    glm::dmat3 normal_matrix{1.0};  // inverse transpose of the model's upper 3x3
    bool mirrored = false;    // det < 0: counter-clockwise triangles appear clockwise on screen
    Material material;
};

struct PreparedScene {
    Scene scene;
    std::vector<PreparedObject> objects;
};

struct PrepareOptions {
    bool optimize_meshes = true;  // mesh/optimize.h: triangle and vertex order for the rasteriser's caches
    std::string source;           // the scene's file, for the message of a scene past the vertex limit
    double max_vertices = kMaxMeshVertices;  // in all the scene's meshes (a test lowers it)
    bool check_world_radius = true;          // each object's bounding radius in world space within 1e-6 to 1e6
};

// Builds every object's mesh (primitives, OBJ files) and normals. Throws InputError for a bad OBJ file,
// ("SOURCE: objects[i]: ...") where the meshes pass max_vertices in all, which is counted before any
// mesh is built, and where an object's bounding radius in world space is outside 1e-6 to 1e6.
PreparedScene prepare_scene(const Scene& scene, const PrepareOptions& options = {});

// M = T * Rz * Ry * Rx * S, rotations in degrees.
glm::dmat4 model_matrix(const Object& object);
// The inverse transpose of the upper 3x3: it keeps normals perpendicular to transformed tangents.
glm::dmat3 normal_matrix(const glm::dmat4& model);
// glm::lookAt.
glm::dmat4 view_matrix(const Camera& camera);
// glm::perspective with depth 0..1 and Y flipped, so that image row 0 is the top and world +Y is up.
glm::dmat4 projection_matrix(const Camera& camera, double aspect);

} // namespace shadelab

namespace shadelab {

// An OBJ file as a scene: the default light and material, the camera fitted to the mesh's bounding
// sphere (looking down -Z at its centre, filling the vertical field of view), the light above and
// to the right of the camera.
PreparedScene prepare_obj(const std::filesystem::path& obj, const PrepareOptions& options = {});

// What the front ends open: "" is the default scene, a path ending in .obj (any case) a framed OBJ
// (prepare_obj), anything else a scene file. Throws InputError naming the file.
PreparedScene load_prepared(const std::string& path);
bool is_obj_path(const std::filesystem::path& path);

} // namespace shadelab
