// Back-face culling before the vertex shader. lavapipe culls a back face only after its vertices
// have been shaded, clipped and set up; on a closed mesh that is about half of all triangles. So each
// frame the renderer copies the triangles that may face the eye into the index buffer it draws, from
// planes computed once per mesh. The rasteriser still culls what is left, and decides the edge-on ones.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

struct FacePlanes {
    // Per triangle, in object space: the unit normal of its counter-clockwise winding (nx, ny, nz) and
    // -n·a (d), so that n·eye + d is the eye's signed distance from the triangle's plane. A zero-area
    // triangle has no plane and gets (0, 0, 0, 1): always kept, left to the rasteriser. Stored as four
    // arrays rather than one vec4 per triangle, so that keep_front_faces tests eight triangles at a
    // time with vector instructions.
    std::vector<float> nx, ny, nz, d;
    glm::vec3 center{0.0f};  // a bounding sphere of the vertices, which bounds the eye's distance
    float radius = 0.0f;     // to every triangle in the margin below

    size_t size() const { return d.size(); }
    glm::vec4 plane(size_t t) const { return {nx[t], ny[t], nz[t], d[t]}; }
};

// Triangles whose plane the eye is within sin(1°) of its distance to them (an angle of 1° from
// edge-on) are kept, whichever side: lavapipe snaps vertices to a sub-pixel grid before its own
// winding test, which can turn a nearly edge-on triangle round, and those are its to decide.
inline constexpr float kEdgeOnMargin = 0.0174524f;  // sin(1°)

FacePlanes face_planes(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);

// Copies the three indices of each triangle that may face `eye` (object space) from `indices`
// (three per plane, in the planes' order) to `out_indices`, and its triangle number to `out_triangles`
// unless that is null, both with room for every triangle. Returns how many triangles it kept. The same test holds for a
// mirrored model: the mirror flips both the winding on screen and the pipeline's front face.
uint32_t keep_front_faces(const FacePlanes& faces, const uint32_t* indices, const glm::vec3& eye, uint32_t* out_indices,
                          uint32_t* out_triangles);

} // namespace shadelab
