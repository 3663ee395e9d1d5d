// glmark2's `shading` scene, run beside shadelab's bench: a private Xvfb, glmark2 --off-screen on
// Mesa's llvmpipe (GL), and its reported frame time per shading.
#pragma once
#include <cstdint>
#include <string>

namespace shadelab {

struct Glmark2Result {
    std::string shading;   // glmark2's name: gouraud, phong, blinn-phong-inf
    double fps = 0;
    double frame_ms = 0;   // glmark2's FrameTime: a mean over the run, not a median
    double cpu_ms = 0;     // its User + System time per frame (--results fps:cpu); 0 if not printed
    std::string line;      // glmark2's result line, as printed
    std::string error;     // empty when the run gave a figure
};

// A private X server for glmark2 to draw on, the first free display from :90: started by the
// constructor, which throws EnvironmentError when Xvfb or glmark2 is missing or Xvfb does not start,
// and stopped by its process id in the destructor. One serves every glmark2 run of a bench.
class Glmark2Display {
public:
    Glmark2Display();
    ~Glmark2Display();
    Glmark2Display(const Glmark2Display&) = delete;
    Glmark2Display& operator=(const Glmark2Display&) = delete;
    const std::string& name() const { return name_; }  // e.g. ":90"

private:
    std::string name_;
    int pid_ = 0;
};

// Reads glmark2's output for its `shading` result line:
//   [shading] ...: FPS: 93 FrameTime: 10.836 ms (User: 14.480 ms, System: 0.370 ms) CpuBusy: 69%
// Without such a line the result has `error` set; without the CPU part, cpu_ms stays 0.
Glmark2Result parse_glmark2_output(const std::string& text, const std::string& shading);

// Runs glmark2's `shading` scene once on `display`, for duration_s seconds, with the model at `model`
// (glmark2's name, e.g. bunny); a run without a result line comes back with `error` set.
Glmark2Result run_glmark2(const Glmark2Display& display, const std::string& shading, const std::string& model,
                          uint32_t width, uint32_t height, double duration_s);

} // namespace shadelab
