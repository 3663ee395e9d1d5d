// The lighting probe's account of one pixel: what the GPU recorded there (render/gpu_probe.h) set
// beside what the oracle evaluates for the same triangle (shading/probe.h), and both as JSON for
// `render --probe` and the viewer's panel.
#pragma once
#include <optional>

#include <nlohmann/json.hpp>

#include "render/gpu_probe.h"
#include "shading/probe.h"

namespace shadelab {

struct ProbeReport {
    GpuProbe gpu;
    PixelProbe oracle;  // for the triangle the GPU drew at the pixel, at the pixel's centre
    // Gouraud: what Phong would evaluate at the pixel (the interpolated point and normal), which no
    // corner sees: where a highlight would be and Gouraud has none. Empty otherwise.
    std::optional<Evaluation> phong_here;
    glm::dvec3 difference_255{0.0};  // (GPU - oracle) value, in 1/255 units
};

// The report for the pixel of the renderer's last frame, or nothing where no object was drawn there.
// The renderer draws with RenderOptions::probe and the pixel set (set_probe_pixel).
std::optional<ProbeReport> probe_report(const Renderer& renderer);

// The GPU's unit vectors from its unnormalised ones, as the shader's cosines imply them.
glm::dvec3 gpu_unit_normal(const GpuProbe& p);
glm::dvec3 gpu_unit_view(const GpuProbe& p);
glm::dvec3 gpu_unit_light(const GpuProbeLight& l);

// { "pixel", "shading", "object", "triangle", "fragments", "gpu": {...}, "oracle": {...},
//   "difference_255" } (docs/render.md lists every key).
nlohmann::json probe_json(const ProbeReport& report);

} // namespace shadelab
