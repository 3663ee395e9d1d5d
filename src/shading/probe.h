// One pixel explained by the oracle: what a shading variant evaluates there, vector by vector and term
// by term, in double precision with the textbook's unit vectors (the lighting probe's CPU side).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/prepare.h"
#include "shading/lighting.h"

namespace shadelab {

// What `shading` evaluates at the centre of pixel (x, y) on triangle `tri` of object `object`:
//   flat: one Evaluation at the centroid with the face normal;
//   Gouraud: one at each corner with its vertex normal, weighted by the perspective-correct barycentrics;
//   Phong and Blinn-Phong: one at the interpolated point with the interpolated normal renormalised.
struct PixelProbe {
    uint32_t object = 0, triangle = 0;
    Shading shading = Shading::Phong;
    std::array<glm::dvec3, 3> corners{};  // the triangle's world positions
    glm::dvec3 bary{1.0 / 3.0};           // the pixel centre's weights (perspective-correct)
    glm::dvec3 centroid{0.0};             // flat: where it is lit
    glm::dvec3 face_normal{0.0};          // flat: the unit world face normal
    glm::dvec3 interpolated_normal{0.0};  // Phong: sum of b_i N_i, of unit N_i, before renormalising
    std::vector<Evaluation> evaluations;  // flat and Phong: 1; Gouraud: 3, one a corner
    glm::dvec3 sum{0.0};                  // the unclamped colour (Gouraud: interpolated)
    glm::dvec3 value{0.0};                // clamped to [0,1]: oracle_color's
};
PixelProbe probe_pixel(const PreparedScene& scene, Shading shading, uint32_t terms, const glm::dmat4& view_proj, int width, int height,
                       int x, int y, uint32_t object, uint32_t tri);

} // namespace shadelab
