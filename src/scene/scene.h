// Plain scene description: what a scene file says, with every default filled in.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

enum class Shading { Flat, Gouraud, Phong, BlinnPhong };
enum class LightType { Point, Directional };
enum class Primitive { Sphere, Icosphere, Torus, Cube, Plane, File };
// How vertex normals are obtained: the mesh's own, or averaged face normals with these weights.
enum class NormalMode { Mesh, Angle, Area, Uniform };

struct Camera {
    glm::dvec3 eye{0, 0, 3};
    glm::dvec3 target{0, 0, 0};
    glm::dvec3 up{0, 1, 0};
    double fov_y = 45;  // vertical, degrees
    double near = 0.1;
    double far = 100;
};

struct Light {
    LightType type = LightType::Point;
    glm::dvec3 position{2, 2, 2};    // point lights
    glm::dvec3 direction{0, -1, 0};  // directional lights: the direction the light travels
    glm::dvec3 ambient{0.1, 0.1, 0.1};
    glm::dvec3 diffuse{1, 1, 1};
    glm::dvec3 specular{1, 1, 1};
};

struct Material {
    glm::dvec3 ambient{1, 0.5, 0.3};
    glm::dvec3 diffuse{1, 0.5, 0.3};
    glm::dvec3 specular{1, 1, 1};
    double shininess = 50;  // finite and > 0
};

// A primitive with its tessellation, or an OBJ file. Fields that a primitive does not use are ignored.
struct MeshSpec {
    Primitive primitive = Primitive::Sphere;
    int segments = 32;     // sphere: around Y; torus: around the main axis
    int rings = 16;        // sphere: pole to pole; torus: around the tube
    int subdivisions = 0;  // icosphere: 0 is the icosahedron; plane: cells per side (>= 1)
    double major = 1.0;    // torus
    double minor = 0.4;    // torus
    std::filesystem::path file;  // Primitive::File: resolved against the scene file's folder
    // "tessellation": "auto" (sphere, icosphere, torus): segments, rings or subdivisions are chosen per
    // render from the projected size and the variant (render/auto_tessellation.h), for this RMSE.
    bool auto_tessellation = false;
    double target_error = 0.01;
    // Primitive::File: the level of detail drawn (mesh/lod.h), as the share of the authored triangles
    // (1: the mesh as authored), or with "detail": "auto" the coarsest level whose geometric error,
    // projected for the view and image height, is within max_error_px (render/auto_detail.h).
    double detail = 1.0;
    bool auto_detail = false;
    double max_error_px = 0.5;
};

struct Object {
    MeshSpec mesh;
    glm::dvec3 translate{0, 0, 0};
    glm::dvec3 rotate{0, 0, 0};  // degrees, applied X, then Y, then Z
    glm::dvec3 scale{1, 1, 1};
    NormalMode normals = NormalMode::Mesh;
    double crease_angle = 180;  // degrees; faces meeting at a sharper angle do not share a vertex normal
    Material material;
};

struct Scene {
    Camera camera;
    glm::dvec3 background{0, 0, 0};
    Shading shading = Shading::Phong;
    std::vector<Light> lights;    // at most kMaxLights
    std::vector<Object> objects;
};

inline constexpr int kMaxLights = 8;

// Names as the scene file and the command line spell them ("flat", "gouraud", "phong", "blinn-phong").
const char* to_string(Shading s);
// Returns false if the name is not a shading variant.
bool parse_shading(const std::string& name, Shading& out);

} // namespace shadelab
