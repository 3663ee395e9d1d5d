// `shadelab render`: a scene to a PNG, headless, with optional timing statistics.
#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace shadelab {

struct RenderArgs {
    std::string scene;  // .json or .obj; empty = the default scene
    std::string shading;
    std::string size = "512x512";
    std::string output = "shadelab.png";
    std::string encoding = "linear";
    int frames = 1;
    bool stats = false;
    std::string device;
};

void add_render_command(CLI::App& app, RenderArgs& args);
// Throws InputError or EnvironmentError; returns the exit code otherwise.
int run_render(const RenderArgs& args);

} // namespace shadelab
