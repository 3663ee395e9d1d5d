// The scenes `shadelab compare` sweeps, and how a tessellation level becomes each primitive's
// segment counts: one number for every kind of mesh, so that levels line up across scenes.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mesh/lod.h"
#include "render/prepare.h"

namespace shadelab {

struct SweepScene {
    std::string name;              // in file names and tables: [a-z0-9-]
    Scene scene;                   // an OBJ given alone is framed into one (prepare_obj)
    std::string purpose;           // what failure it exposes, for the report
    std::string source;            // for messages: the file given, or "built-in scene NAME"
    // Each mesh from a file read and simplified once for the sweep, by object index (null for
    // primitives), so that every variant, level, reference and the light arc draw the same levels.
    std::vector<std::shared_ptr<const LodChain>> chains;
};

// The built-in set, each chosen to expose one failure. The OBJ is written into `work_dir` first.
// Meshes from files get chains of `details` (shares, the first 1).
std::vector<SweepScene> builtin_scenes(const std::filesystem::path& work_dir, const std::vector<double>& details = default_detail_shares());
// A scene file (.json) or mesh (.obj) given on the command line. Throws InputError.
SweepScene load_sweep_scene(const std::string& path, const std::vector<double>& details = default_detail_shares());

// Levels from `coarse` to `fine`, `count` of them, a geometric series rounded to integers.
std::vector<int> geometric_levels(int coarse, int fine, int count);

// One step of a sweep: every primitive at `tessellation`, every mesh from a file at `detail`, the
// share of its authored triangles. Tessellation levels (about 8 = very coarse, 256 = fine):
//   sphere: segments = level, rings = level / 2; torus: segments = level, rings = level / 2;
//   icosphere: subdivisions = round(log2(level / 8)) + 1, at most 6; plane: level / 8 cells per side;
//   cube: each triangle split into (level / 8)^2, its averaged normals recomputed on the split mesh.
// A mesh from a file is never split: its axis is its level of detail (mesh/lod.h).
struct Level {
    int tessellation = 8;
    double detail = 1.0;
};

// What a scene is swept over. `tessellations` and `details` are each taken from coarse to fine; a
// scene of primitives only gets one step per tessellation (detail 1), one of meshes from files only a
// step per detail its chains all reach, and a scene of both a step per entry of the longer list, the
// shorter one's finest entry repeated past its end. `skipped` receives the details no chain reached.
std::vector<Level> sweep_levels(const SweepScene& scene, std::vector<int> tessellations, std::vector<double> details,
                                std::vector<double>* skipped = nullptr);

// Whether the scene has primitives, and meshes from files: which axes its levels are on.
bool has_primitives(const SweepScene& scene);
bool has_files(const SweepScene& scene);

// "tessellation 16", "detail 1/4", or "tessellation 16, detail 1/4", as the scene uses them.
std::string level_text(const SweepScene& scene, const Level& level);

// The scene at `level`, with each mesh from a file's error projected for an image `view_height` high.
PreparedScene prepare_at_level(const SweepScene& scene, const Level& level, int view_height = 0);

// Each triangle split into k x k by a regular barycentric grid; positions interpolated linearly
// (the surface does not change), normals interpolated and renormalised. Throws InputError, before
// splitting anything, where the result would pass kMaxMeshVertices (mesh/primitives.h).
Mesh subdivide(const Mesh& mesh, int k);

// True if every object has an exact implicit form, so the reference is the analytic ray-cast.
bool analytic(const SweepScene& scene);

} // namespace shadelab
