#include "shading/lighting.h"

#include <cmath>

namespace shadelab {

ShadeLight shade_light(const Light& light) {
    ShadeLight s;
    s.position = light.type == LightType::Point ? glm::dvec4(light.position, 1.0) : glm::dvec4(-light.direction, 0.0);
    s.la = light.ambient;
    s.ld = light.diffuse;
    s.ls = light.specular;
    return s;
}

std::vector<ShadeLight> shade_lights(const std::vector<Light>& lights) {
    std::vector<ShadeLight> out;
    for (const Light& l : lights) out.push_back(shade_light(l));
    return out;
}

glm::dvec3 safe_normalize(const glm::dvec3& v) {
    double len2 = glm::dot(v, v);
    return len2 > 0.0 ? v / std::sqrt(len2) : glm::dvec3(0.0);
}

// The shader raises a whole n by repeated squaring (shaders/lighting.glsl); std::pow here is the
// value that approximates, independently of how it is computed.
double specular_power(double x, double n) {
    return x > 0.0 ? std::pow(x, n) : 0.0;
}

glm::dvec3 light_vector(const ShadeLight& light, const glm::dvec3& P) {
    return glm::dvec3(light.position) - P * light.position.w;
}

namespace {

// The model, once for both entry points: `each` sees every light's terms as they are added.
template <class EachLight>
glm::dvec3 model(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& eye, const std::vector<ShadeLight>& lights,
                 const Material& material, bool blinn, uint32_t terms, EachLight&& each) {
    const glm::dvec3 ma = material.ambient;
    const glm::dvec3 md = material.diffuse;
    const glm::dvec3 ms = material.specular;
    const double n = material.shininess;
    const glm::dvec3 to_eye = eye - P;
    const glm::dvec3 V = safe_normalize(to_eye);
    const glm::dvec3 unit_N = safe_normalize(N);
    glm::dvec3 I(0.0);
    for (const ShadeLight& light : lights) {
        const glm::dvec3 la = light.la;
        const glm::dvec3 ld = light.ld;
        const glm::dvec3 ls = light.ls;
        const glm::dvec3 to_light = light_vector(light, P);
        const glm::dvec3 L = safe_normalize(to_light);
        TermsOfLight t;
        t.L = L;
        // The textbook's unit vectors for every variant: the shader takes its cosines from vectors it
        // never normalises instead (shaders/lighting.glsl), and the tests check it against these.
        const double NdotL = glm::dot(unit_N, L);
        t.NdotL = NdotL;
        t.R = 2.0 * NdotL * unit_N - L;
        t.H = safe_normalize(L + V);
        t.VdotR = glm::dot(V, t.R);
        t.NdotH = glm::dot(unit_N, t.H);
        if (terms & SHADELAB_TERM_AMBIENT)
            t.ambient = la * ma;
        if (NdotL > 0.0) {
            if (terms & SHADELAB_TERM_DIFFUSE)
                t.diffuse = ld * md * NdotL;
            if (terms & SHADELAB_TERM_SPECULAR) {
                const double base = blinn ? t.NdotH : t.VdotR;
                t.power = specular_power(base, n);
                t.specular = ls * ms * t.power;
            }
        }
        I += t.ambient + t.diffuse + t.specular;
        each(t);
    }
    return I;
}

} // namespace

glm::dvec3 illuminate(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& eye, const std::vector<ShadeLight>& lights,
                      const Material& material, bool blinn, uint32_t terms) {
    return model(P, N, eye, lights, material, blinn, terms, [](const TermsOfLight&) {});
}

Evaluation evaluate(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& eye, const std::vector<ShadeLight>& lights,
                    const Material& material, bool blinn, uint32_t terms) {
    Evaluation e;
    e.P = P;
    e.N = safe_normalize(N);
    e.V = safe_normalize(eye - P);
    e.sum = model(P, N, eye, lights, material, blinn, terms, [&](const TermsOfLight& t) { e.lights.push_back(t); });
    return e;
}

} // namespace shadelab
