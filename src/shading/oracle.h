// The CPU oracle: the four shading variants evaluated in double precision at pixel centres, and an
// independent pixel-centre rasteriser that says which triangle should cover each pixel.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"
#include "render/prepare.h"

namespace shadelab {

// Where a pixel centre falls on one triangle.
struct PixelHit {
    glm::dvec3 bary;      // perspective-correct barycentrics (they weight world-space attributes)
    glm::dvec3 edge_px;   // signed distance of the centre to each edge in pixels, > 0 inside
    double depth = 0;     // z/w, Vulkan's 0..1 depth
    bool front = false;   // front-facing, as the GPU culls (mirrored objects flip the winding)
};

// The view the GPU renders with, for an image of width x height pixels.
glm::dmat4 view_projection(const Scene& scene, int width, int height);

// The hit of the centre of pixel (x, y) on triangle `tri` of object `object`, or nothing if the
// triangle is degenerate on screen or crosses the eye plane.
std::optional<PixelHit> pixel_hit(const PreparedScene& scene, const glm::dmat4& view_proj, int width, int height, int x, int y,
                                  uint32_t object, uint32_t tri);

// The model's colour at pixel (x, y) for the given triangle, shaded the way `shading` shades it,
// clamped to [0,1]. The triangle must be hit (pixel_hit has a value). `terminator` as illuminate's
// (shading/lighting.h), at every point the variant evaluates the model.
glm::dvec3 oracle_color(const PreparedScene& scene, Shading shading, uint32_t terms, const glm::dmat4& view_proj, int width,
                        int height, int x, int y, uint32_t object, uint32_t tri, double terminator = -1);

// Per pixel: (object + 1, triangle) of the nearest front-facing triangle whose edges contain the
// centre by more than `margin_px`, and whether any front face comes within margin_px of the centre.
struct Visibility {
    std::vector<glm::uvec2> ids;       // (0, 0) where no triangle surely covers the centre
    std::vector<uint8_t> maybe;        // 1 where some front face contains the centre within the margin
    std::vector<double> depth;         // depth of the triangle in ids, 1.0 where none
};
Visibility oracle_visibility(const PreparedScene& scene, int width, int height, double margin_px);

// The oracle's picture for the triangles named in `ids` (as the GPU's ID attachment reports them);
// background where the ID is 0.
ImageF oracle_image(const PreparedScene& scene, Shading shading, uint32_t terms, int width, int height,
                    const std::vector<glm::uvec2>& ids);

} // namespace shadelab
