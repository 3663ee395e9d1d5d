// The viewer: the scene in a GLFW window, with a Dear ImGui panel to change it live (`shadelab view`).
#pragma once
#include <string>

namespace shadelab {

struct ViewArgs {
    std::string scene;                     // .json or .obj; empty = the default scene
    std::string shading;                   // overrides the scene's variant, as for render
    std::string size = "1024x720";         // the window's size
    int frames = 0;                        // 0: until the window is closed; N: draw N frames and exit
    std::string screenshot;                // the last presented picture, written when the viewer ends
    bool hide_ui = false;                  // no panel and no markers: the picture equals `render`'s
    std::string device;
    std::string shaders;                   // folder watched for hot reload; default: the source tree's
    std::string save = "shadelab-view.json";  // where S writes the scene
    bool save_at_exit = false;             // also write it when the viewer ends (scripted runs)
    std::string term = "full";             // the term view to start with
    std::string split;                     // non-empty: start split, this variant on the right
    bool edges = false;                    // start with the edges overlay on
    bool heat = false;                     // start with the heat map on
};

// Throws InputError or EnvironmentError (no display, no device); returns the exit code otherwise.
int run_view(const ViewArgs& args);

} // namespace shadelab
