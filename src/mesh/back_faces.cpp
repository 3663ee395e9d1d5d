#include "mesh/back_faces.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace shadelab {

FacePlanes face_planes(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
    FacePlanes f;
    const size_t triangles = indices.size() / 3;
    f.nx.resize(triangles);
    f.ny.resize(triangles);
    f.nz.resize(triangles);
    f.d.resize(triangles);
    // In double: the plane of a long thin triangle far from the origin loses digits in float.
    for (size_t t = 0; t < triangles; ++t) {
        const glm::dvec3 a = positions[indices[3 * t]], b = positions[indices[3 * t + 1]], c = positions[indices[3 * t + 2]];
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double len = glm::length(n);
        const glm::vec4 plane = len > 0.0 ? glm::vec4(glm::dvec4(n / len, -glm::dot(n / len, a))) : glm::vec4(0, 0, 0, 1);
        f.nx[t] = plane.x;
        f.ny[t] = plane.y;
        f.nz[t] = plane.z;
        f.d[t] = plane.w;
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

// Eight lanes of GCC's and Clang's portable vector extension, lowered to what the target has (on
// x86-64 without AVX, pairs of SSE2 registers).
typedef float Floats8 __attribute__((vector_size(32)));
typedef int32_t Ints8 __attribute__((vector_size(32)));

// Through a reference: a function returning a 32-byte vector has no fixed ABI without AVX.
Floats8& load8(Floats8& v, const float* p) {
    std::memcpy(&v, p, sizeof(v));
    return v;
}

// Copies triangle t's three indices to slot `kept` of the output, and its number.
template <bool kNumbers>
void put(const uint32_t* indices, size_t t, uint32_t kept, uint32_t* out_indices, uint32_t* out_triangles) {
    out_indices[3 * size_t(kept)] = indices[3 * t];
    out_indices[3 * size_t(kept) + 1] = indices[3 * t + 1];
    out_indices[3 * size_t(kept) + 2] = indices[3 * t + 2];
    if constexpr (kNumbers) out_triangles[kept] = uint32_t(t);
}

template <bool kNumbers>
uint32_t keep(const FacePlanes& faces, const uint32_t* indices, const glm::vec3& eye, uint32_t* out_indices,
              uint32_t* out_triangles) {
    // The eye is at most |eye - center| + radius from any triangle.
    const float margin = kEdgeOnMargin * (glm::length(eye - faces.center) + faces.radius);
    const size_t triangles = faces.size();
    const float *nx = faces.nx.data(), *ny = faces.ny.data(), *nz = faces.nz.data(), *d = faces.d.data();
    uint32_t kept = 0;
    size_t t = 0;
    // Eight triangles at a time. A mesh in vertex-cache order keeps or drops neighbours together (the
    // bunny seen by `bench`: 49% of its blocks of eight all face away, 38% all face the eye), so a
    // block is skipped or copied whole, and only a mixed one is copied triangle by triangle.
    const Ints8 bits = {1, 2, 4, 8, 16, 32, 64, 128};
    // Bit j set where triangle j of the eight whose planes start at these pointers may face the eye.
    auto block_mask = [&](const float* x, const float* y, const float* z, const float* w) {
        Floats8 vx, vy, vz, vw;
        const Floats8 distance = load8(vx, x) * eye.x + load8(vy, y) * eye.y + load8(vz, z) * eye.z + load8(vw, w);
        const Ints8 in = (distance > -margin) & bits;
        return uint32_t(in[0] | in[1] | in[2] | in[3] | in[4] | in[5] | in[6] | in[7]);
    };
    // Branch-free: each of the `count` triangles from `first` is written, and the count moves on only
    // over the kept ones.
    auto copy_kept = [&](size_t first, size_t count, uint32_t mask) {
        for (size_t j = 0; j < count; ++j) {
            put<kNumbers>(indices, first + j, kept, out_indices, out_triangles);
            kept += (mask >> j) & 1u;
        }
    };
    for (; t + 8 <= triangles; t += 8) {
        const uint32_t mask = block_mask(nx + t, ny + t, nz + t, d + t);
        if (mask == 0) continue;
        if (mask == 0xffu) {
            std::memcpy(out_indices + 3 * size_t(kept), indices + 3 * t, 24 * sizeof(uint32_t));
            if constexpr (kNumbers) std::iota(out_triangles + kept, out_triangles + kept + 8, uint32_t(t));
            kept += 8;
            continue;
        }
        copy_kept(t, 8, mask);
    }
    // The last one to seven triangles: the same test on a block padded with zeros, whose extra lanes
    // are not read, so that every triangle is decided by the one expression above.
    const size_t rest = triangles - t;
    if (rest == 0) return kept;
    float x[8] = {}, y[8] = {}, z[8] = {}, w[8] = {};
    std::copy(nx + t, nx + triangles, x);
    std::copy(ny + t, ny + triangles, y);
    std::copy(nz + t, nz + triangles, z);
    std::copy(d + t, d + triangles, w);
    copy_kept(t, rest, block_mask(x, y, z, w));
    return kept;
}

} // namespace

uint32_t keep_front_faces(const FacePlanes& faces, const uint32_t* indices, const glm::vec3& eye, uint32_t* out_indices,
                          uint32_t* out_triangles) {
    return out_triangles ? keep<true>(faces, indices, eye, out_indices, out_triangles)
                         : keep<false>(faces, indices, eye, out_indices, nullptr);
}

} // namespace shadelab
