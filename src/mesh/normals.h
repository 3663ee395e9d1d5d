// Face normals from the winding, and vertex normals as averaged face normals.
#pragma once
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace shadelab {

// normalize((p1-p0) x (p2-p0)): the normal a counter-clockwise triangle faces. A zero-area
// (degenerate) triangle returns (0,0,0), never NaN. Degenerate means |cross| <= 1e-6 * (longest edge)^2,
// which takes in points collinear up to float rounding, and non-finite corners.
glm::vec3 face_normal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

// Replaces mesh.normals by averaged face normals, weighted by `mode` (Angle: the corner angle, Area: the
// triangle's area, Uniform: 1). mode must not be NormalMode::Mesh. Vertices at the same position share
// faces (seams are welded for the average). Where two faces meet at more than crease_angle_deg, their
// corners get separate vertices, so the mesh may gain vertices. A vertex whose average cancels to zero
// falls back to the normal of its first non-degenerate face; with none, to (0,0,1). Never NaN.
// In detail: a corner averages the faces at its position whose normals are within crease_angle_deg of its
// own face's (all of them at 180; a degenerate corner takes all); degenerate faces add nothing. A vertex
// keeps its index for the first normal it gets, copies for other normals are appended, and a vertex in no
// triangle gets (0,0,1). Throws std::invalid_argument for NormalMode::Mesh, a NaN angle or a bad index.
void compute_vertex_normals(Mesh& mesh, NormalMode mode, double crease_angle_deg);

} // namespace shadelab
