// glmark2's `shading` scene, run beside shadelab's bench: a private Xvfb, glmark2 --off-screen on
// Mesa's llvmpipe (GL), and its reported frame time per shading.
#pragma once
#include <string>
#include <vector>

namespace shadelab {

struct Glmark2Result {
    std::string shading;   // glmark2's name: gouraud, phong, blinn-phong-inf
    double fps = 0;
    double frame_ms = 0;   // glmark2's FrameTime: a mean over the run, not a median
    std::string line;      // glmark2's result line, as printed
    std::string error;     // empty when the run gave a figure
};

// Starts Xvfb on the first free display from :90, runs each shading for duration_s seconds with the
// model at `model` (glmark2's name, e.g. bunny), and stops Xvfb by its process id. Throws
// EnvironmentError when Xvfb or glmark2 is missing or Xvfb does not start.
std::vector<Glmark2Result> run_glmark2(const std::vector<std::string>& shadings, const std::string& model,
                                       uint32_t width, uint32_t height, double duration_s);

} // namespace shadelab
