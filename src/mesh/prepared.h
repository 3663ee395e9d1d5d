// A prepared scene: each object of a scene as a mesh with normals, its model and normal matrices, its
// material and its level of detail, all in double precision. What both renderers draw, the GPU
// (gpu/scene_gpu.h) and the CPU oracle (shading/oracle.h); render/prepare.h makes it from a scene.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/lod.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace shadelab {

// Which level of detail (mesh/lod.h) a mesh from a file is drawn at.
struct DetailChoice {
    double share = 1;               // of the authored triangles; 1 is the mesh as authored
    size_t triangles = 0;           // drawn
    size_t authored_triangles = 0;
    double error = 0;               // geometric error, object units (0 as authored)
    double error_px = 0;            // projected for PrepareOptions::view_height (render/auto_detail.h); 0 without one
    bool sloppy = false;            // meshopt_simplifySloppy made it
};

struct PreparedObject {
    Mesh mesh;                // object space, normals filled in
    glm::dmat4 model{1.0};
    glm::dmat3 normal_matrix{1.0};  // inverse transpose of the model's upper 3x3
    bool mirrored = false;    // det < 0: counter-clockwise triangles appear clockwise on screen
    Material material;
    DetailChoice detail;      // meshes from files only
    // The chain the level was chosen from, where one was given (PrepareOptions::chains); null otherwise.
    // Shared by every preparation of the scene that is given it.
    std::shared_ptr<const LodChain> lod;
};

struct PreparedScene {
    Scene scene;
    std::vector<PreparedObject> objects;
};

} // namespace shadelab
