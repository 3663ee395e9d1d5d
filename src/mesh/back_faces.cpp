#include "mesh/back_faces.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

FacePlanes face_planes(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
    FacePlanes f;
    const size_t triangles = indices.size() / 3;
    f.planes.resize(triangles);
    // In double: the plane of a long thin triangle far from the origin loses digits in float.
    for (size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 a = positions[indices[3 * t]], b = positions[indices[3 * t + 1]], c = positions[indices[3 * t + 2]];
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double len = glm::length(n);
        f.planes[t] = len > 0.0 ? glm::vec4(glm::dvec4(n / len, -glm::dot(n / len, a))) : glm::vec4(0, 0, 0, 1);
    }
    if (positions.empty()) return f;
    glm::dvec3 lo = positions[0], hi = positions[0];
    for (const glm::vec3& p : positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 center = 0.5 * (lo + hi);
    double r2 = 0.0;
    for (const glm::vec3& p : positions) r2 = std::max(r2, glm::dot(glm::dvec3(p) - center, glm::dvec3(p) - center));
    f.center = glm::vec3(center);
    // A little over, so that float rounding of the centre cannot leave a vertex outside.
    f.radius = float(std::sqrt(r2) * (1.0 + 1e-6));
    return f;
}

namespace {

template <bool kNumbers>
uint32_t keep(const FacePlanes& faces, const uint32_t* indices, const glm::vec3& eye, uint32_t* out_indices,
              uint32_t* out_triangles) {
    // The eye is at most |eye - center| + radius from any triangle.
    const float margin = kEdgeOnMargin * (glm::length(eye - faces.center) + faces.radius);
    const glm::vec4 e(eye, 1.0f);
    const size_t triangles = faces.planes.size();
    uint32_t kept = 0;
    // Branch-free: every triangle is written, and the count moves on only over the kept ones.
    for (size_t t = 0; t < triangles; ++t) {
        out_indices[3 * kept] = indices[3 * t];
        out_indices[3 * kept + 1] = indices[3 * t + 1];
        out_indices[3 * kept + 2] = indices[3 * t + 2];
        if constexpr (kNumbers) out_triangles[kept] = uint32_t(t);
        kept += glm::dot(faces.planes[t], e) > -margin ? 1u : 0u;
    }
    return kept;
}

} // namespace

uint32_t keep_front_faces(const FacePlanes& faces, const uint32_t* indices, const glm::vec3& eye, uint32_t* out_indices,
                          uint32_t* out_triangles) {
    return out_triangles ? keep<true>(faces, indices, eye, out_indices, out_triangles)
                         : keep<false>(faces, indices, eye, out_indices, nullptr);
}

} // namespace shadelab
