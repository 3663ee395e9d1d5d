// Turns a scene description into what both renderers (the GPU and the CPU oracle) draw: a PreparedScene
// (mesh/prepared.h), each object's mesh with normals and its matrices (scene/transforms.h), all computed
// once in double precision.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mesh/lod.h"
#include "mesh/mesh.h"
#include "mesh/prepared.h"
#include "mesh/primitives.h"
#include "scene/scene.h"
#include "scene/transforms.h"

namespace shadelab {

struct PrepareOptions {
    bool optimize_meshes = true;  // mesh/optimize.h: triangle and vertex order for the rasteriser's caches
    std::string source;           // the scene's file, for the message of a scene past the vertex limit
    double max_vertices = kMaxMeshVertices;  // in all the scene's meshes (a test lowers it)
    // The image height the scene is drawn at: "detail": "auto" chooses its level for it, and
    // DetailChoice::error_px is projected to it. 0: no view known, and "auto" draws the mesh in full.
    int view_height = 0;
    // Meshes from files already read, and simplified, by object index (chains_of a preparation of the
    // same scene): each such object's authored mesh and levels are taken from its chain rather than read
    // and simplified again. A null entry, or none, reads the file.
    std::vector<std::shared_ptr<const LodChain>> chains;
};

// Builds every object's mesh (primitives, OBJ files) and normals. Throws InputError for a bad OBJ file,
// and ("SOURCE: objects[i]: ...") where the meshes pass max_vertices in all.
PreparedScene prepare_scene(const Scene& scene, const PrepareOptions& options = {});

// Each object's PreparedObject::lod, for PrepareOptions::chains.
std::vector<std::shared_ptr<const LodChain>> chains_of(const PreparedScene& scene);

} // namespace shadelab

namespace shadelab {

// An OBJ file as a scene: the default light and material, the camera fitted to the mesh's bounding
// sphere (looking at its centre, filling the vertical field of view), the light above and to the right
// of the camera. The camera looks down -Z, unless from +Z it sees less than a tenth of the faces' area
// that it sees from the best of the six axis directions (a model seen edge-on or from behind); it then
// looks from that direction (prepare.cpp says how the area is counted and equals are ordered).
PreparedScene prepare_obj(const std::filesystem::path& obj, const PrepareOptions& options = {});

// What the front ends open: "" is the default scene, a path ending in .obj (any case) a framed OBJ
// (prepare_obj), anything else a scene file. Throws InputError naming the file.
PreparedScene load_prepared(const std::string& path, PrepareOptions options = {});
bool is_obj_path(const std::filesystem::path& path);

} // namespace shadelab
