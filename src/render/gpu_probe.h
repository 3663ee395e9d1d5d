// The lighting probe's GPU side: what a PROBE pipeline (RenderOptions::probe) evaluated at one pixel,
// read back from its storage buffer (shaders/probe.glsl) after the frame, in the shader's own terms.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "render/renderer.h"

namespace shadelab {

struct GpuProbeLight {
    glm::dvec3 l{0.0};   // P to the light, as the shader has it (not normalised)
    double NdotL = 0;
    double base = 0;     // V.R, or N.H for Blinn-Phong
    double power = 0;    // max(base, 0)^n as added; 0 where N.L <= 0
    glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};  // each term as added to the sum
};

struct GpuProbe {
    int x = 0, y = 0;
    uint32_t object = 0, triangle = 0;  // the mesh's triangle, as read_back's IDs give it
    uint32_t fragments = 0;             // fragments shaded at the pixel (the nearest is the one drawn)
    double depth = 0;
    glm::dvec3 position{0.0};  // world P; flat: the centroid it was lit at
    glm::dvec3 normal{0.0};    // N as the shader has it, never normalised (flat: the face normal)
    double normal_length = 0;
    glm::dvec3 eye{0.0};       // eye - P
    std::vector<GpuProbeLight> lights;  // flat, Phong and Blinn-Phong: one a light; Gouraud: none
    glm::dvec3 sum{0.0};       // the unclamped colour (Gouraud: as interpolated)
    glm::dvec3 value{0.0};     // the clamped colour written to the pixel
    std::array<glm::dvec3, 3> vertex_colors{};  // Gouraud: the triangle's corners', in the mesh's order
};

// Sets the pixel the next frames record (from the top-left corner), forgetting what the last recorded.
// Only while no frame is in flight; the renderer must have been made with RenderOptions::probe.
void set_probe_pixel(Renderer& renderer, int x, int y);

// What the last frame recorded at the probe pixel: the nearest of the fragments shaded there, or
// nothing if none was (no object there). Throws EnvironmentError if more fragments reached the pixel
// than the buffer keeps (SHADELAB_PROBE_FRAGMENTS), so that the nearest may be missing.
std::optional<GpuProbe> read_probe(const Renderer& renderer);

} // namespace shadelab
