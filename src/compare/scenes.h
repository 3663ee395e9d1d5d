// The scenes `shadelab compare` sweeps, and how a tessellation level becomes each primitive's
// segment counts: one number for every kind of mesh, so that levels line up across scenes.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "render/prepare.h"

namespace shadelab {

struct SweepScene {
    std::string name;              // in file names and tables: [a-z0-9-]
    Scene scene;                   // objects' tessellations are overwritten per level
    std::filesystem::path obj;     // set for an OBJ scene (framed by prepare_obj)
    std::string purpose;           // what failure it exposes, for the report
    std::string source;            // for messages: the file given, or "built-in scene NAME"
};

// The built-in set, each chosen to expose one failure. The OBJ is written into `work_dir` first.
std::vector<SweepScene> builtin_scenes(const std::filesystem::path& work_dir);
// A scene file (.json) or mesh (.obj) given on the command line. Throws InputError.
SweepScene load_sweep_scene(const std::string& path);

// Levels from `coarse` to `fine`, `count` of them, a geometric series rounded to integers.
std::vector<int> geometric_levels(int coarse, int fine, int count);

// The scene at tessellation `level` (about 8 = very coarse, 256 = fine):
//   sphere: segments = level, rings = level / 2; torus: segments = level, rings = level / 2;
//   icosphere: subdivisions = round(log2(level / 8)) + 1, at most 6; plane: level / 8 cells per side;
//   cube and OBJ meshes: each triangle split into (level / 8)^2 (a cube's averaged normals are then
//   recomputed on the split mesh; an OBJ's split vertices take interpolated, renormalised normals).
PreparedScene prepare_at_level(const SweepScene& scene, int level);

// Each triangle split into k x k by a regular barycentric grid; positions interpolated linearly
// (the surface does not change), normals interpolated and renormalised. Throws InputError, before
// splitting anything, where the result would pass kMaxMeshVertices (mesh/primitives.h).
Mesh subdivide(const Mesh& mesh, int k);

// Throws the InputError that prepare_at_level(scene, level) would throw for a split past that limit
// ("SOURCE at tessellation L: ..."), splitting nothing: the bunny's 69,666 triangles at the default
// reference level, 1024, would be 584M vertices. `compare` checks its finest level before it starts.
void check_split(const SweepScene& scene, int level);

// True if every object has an exact implicit form, so the reference is the analytic ray-cast.
bool analytic(const SweepScene& scene);

} // namespace shadelab
