#include "app/view_command.h"

namespace shadelab {

void add_view_command(CLI::App& app, ViewArgs& a) {
    CLI::App* cmd = app.add_subcommand("view", "Explore a scene live in a window (GLFW + Dear ImGui)");
    cmd->add_option("scene", a.scene, "Scene file (.json) or mesh (.obj); default: the built-in sphere scene");
    cmd->add_option("--shading", a.shading, "flat | gouraud | phong | blinn-phong (default: the scene's)");
    cmd->add_option("--size", a.size, "Window size WxH")->capture_default_str();
    cmd->add_option("--frames", a.frames, "Draw N frames, then exit (for scripted runs)")->check(CLI::Range(1, 100000));
    cmd->add_option("--screenshot", a.screenshot, "PNG of the last presented frame, written when the viewer ends (F12 writes numbered ones)");
    cmd->add_flag("--hide-ui", a.hide_ui, "No panel or markers: the picture is exactly what `render` draws");
    cmd->add_option("--device", a.device, "Vulkan device: an index or part of its name");
    cmd->add_option("--shaders", a.shaders, "Folder of GLSL sources to hot-reload (default: the source tree's shaders/)");
    cmd->add_option("--save", a.save, "Scene file that S writes")->capture_default_str();
    cmd->add_flag("--save-at-exit", a.save_at_exit, "Also write the scene file when the viewer ends");
    cmd->add_option("--term", a.term, "Start with one term: full | ambient | diffuse | specular")
        ->check(CLI::IsMember({"full", "ambient", "diffuse", "specular"}))
        ->capture_default_str();
    cmd->add_flag("--edges", a.edges, "Start with the edges overlay on");
    cmd->add_flag("--heat", a.heat, "Start with the difference heat map against Phong at high tessellation");
    cmd->add_option("--split", a.split, "Start in split view with this variant right of the divider");
}

} // namespace shadelab
