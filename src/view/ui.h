// The viewer's Dear ImGui panel: every setting of the live scene, the frame's figures, and the
// markers drawn over the picture (lights, the split divider). It edits a ViewState and says what
// the change needs: new uniforms only, or new meshes and pipelines.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mesh/lod.h"
#include "render/prepare.h"
#include "scene/scene.h"
#include "shared.h"

namespace shadelab {

struct ViewState {
    Scene scene;    // the live scene; scene.shading is the variant drawn (left of the divider when split)
    Camera home;    // the camera R returns to
    uint32_t terms = SHADELAB_TERM_ALL;  // SHADELAB_TERM_ALL or exactly one term
    bool split = false;
    bool edges = false;              // the wireframe overlay
    bool heat = false;               // the difference heat map against the fine Phong reference
    float heat_range = 0.1f;         // the difference at the top of the colour bar
    float heat_largest = 0;          // the largest difference in the last heat map
    bool edges_supported = true;     // fillModeNonSolid
    Shading right = Shading::Phong;  // the variant right of the divider
    float divider = 0.5f;            // fraction of the width
    int object = 0;                  // the object the material and mesh controls edit
    std::filesystem::path obj_file;  // the OBJ the viewer opened, offered as a mesh choice; may be empty
    // Each mesh file's levels of detail (mesh/lod.h), made once (ensure_chains) and drawn from by every
    // renderer: the detail slider picks among them, "auto" again as the camera moves.
    std::map<std::filesystem::path, std::shared_ptr<const LodChain>> chains;
    int dragged_light = -1;          // a point light being dragged in the view
    bool dragging_divider = false;

    // Shown in the panel.
    std::string device;
    size_t triangles = 0;
    std::vector<DetailChoice> details;  // each object's level as drawn (meshes from files)
    uint32_t width = 0, height = 0;
    double cpu_ms = 0, gpu_ms = 0;
    std::filesystem::path shader_dir;  // watched for hot reload; empty: not watched
    std::string shader_error;          // the last failed compile; empty once one succeeds
    std::string status;                // what the last screenshot or save did
};

struct PanelActions {
    bool uniforms = false;    // camera, lights, materials or background changed
    bool rebuild = false;     // meshes, normals, variant, terms or the light count changed
    bool screenshot = false;
    bool save = false;
    bool reset_camera = false;
};

// Builds the panel for this frame (between ImGui::NewFrame and ImGui::Render).
PanelActions draw_panel(ViewState& state);

// Draws a marker at each point light and the split divider, and lets the mouse drag them; returns
// true if a light moved (the divider only changes state.divider). Call after draw_panel.
bool draw_view_overlays(ViewState& state);

} // namespace shadelab
