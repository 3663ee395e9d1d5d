// The Phong illumination model in double precision: the CPU oracle's copy of shaders/lighting.glsl,
// written term for term with the same names (la, ld, ls, ma, md, ms, n).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shared.h"

namespace shadelab {

// A light as the shaders see it: position.w = 1 for a point light at position.xyz,
// 0 for a directional light with position.xyz = -direction.
struct ShadeLight {
    glm::dvec4 position;
    glm::dvec3 la, ld, ls;
};

ShadeLight shade_light(const Light& light);
std::vector<ShadeLight> shade_lights(const std::vector<Light>& lights);

// A zero vector stays zero (GLSL's normalize would be undefined).
glm::dvec3 safe_normalize(const glm::dvec3& v);
// max(x, 0)^n, 0 for x <= 0 (GLSL's pow is undefined for x < 0 and 0^0).
double specular_power(double x, double n);
// P to the light, not normalised: position - P for a point light, -direction for a directional one.
glm::dvec3 light_vector(const ShadeLight& light, const glm::dvec3& P);

// The unclamped sum over lights at P with normal N (of any length), seen from `eye`. terms:
// SHADELAB_TERM_* bits.
glm::dvec3 illuminate(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& eye, const std::vector<ShadeLight>& lights,
                      const Material& material, bool blinn, uint32_t terms = SHADELAB_TERM_ALL);

// One light's part of the model at a point, as illuminate() takes it.
struct TermsOfLight {
    glm::dvec3 L{0.0};  // unit, to the light
    glm::dvec3 R{0.0};  // 2(N.L)N - L (Phong's)
    glm::dvec3 H{0.0};  // normalize(L + V) (Blinn-Phong's)
    double NdotL = 0, VdotR = 0, NdotH = 0;
    double power = 0;  // max(V.R, 0)^n, or max(N.H, 0)^n for Blinn-Phong; 0 where N.L <= 0
    glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};  // 0 where the term is off (terms)
};

// The model at one point with each term kept: the lighting probe's account of a pixel.
struct Evaluation {
    glm::dvec3 P{0.0};  // world position
    glm::dvec3 N{0.0};  // unit world normal
    glm::dvec3 V{0.0};  // unit, to the eye
    std::vector<TermsOfLight> lights;
    glm::dvec3 sum{0.0};  // illuminate()'s value, exactly: the same code computes both
};
Evaluation evaluate(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& eye, const std::vector<ShadeLight>& lights,
                    const Material& material, bool blinn, uint32_t terms = SHADELAB_TERM_ALL);

} // namespace shadelab
