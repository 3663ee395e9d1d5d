// Tessellated primitives in object space, with their exact analytic vertex normals.
#pragma once
#include "mesh/mesh.h"

namespace shadelab {

// The most vertices a mesh built here (or split by `compare`) may have: far more than any scene needs
// (a 4096 x 4096 sphere), and few enough that the vertex and index counts, and the memory they take,
// cannot overflow.
constexpr double kMaxMeshVertices = 1 << 25;

// UV sphere of radius 1, poles on +-Y. segments >= 3 around Y, rings >= 2 from pole to pole.
// Pole caps are single triangles (no zero-area triangles are emitted).
Mesh make_sphere(int segments, int rings);
// Icosahedron of radius 1, each face split into 4 `subdivisions` times (0 = the icosahedron, 20 triangles).
Mesh make_icosphere(int subdivisions);
// Torus around the Y axis: tube centre at distance `major` from the origin, tube radius `minor`.
// segments >= 3 around Y, rings >= 3 around the tube.
Mesh make_torus(double major, double minor, int segments, int rings);
// The cube [-1,1]^3 with 24 vertices: a normal per face.
Mesh make_cube();
// The square [-1,1]^2 in XZ at y = 0, normal +Y, with subdivisions x subdivisions cells (subdivisions >= 1).
Mesh make_plane(int subdivisions);

// How many vertices make_* builds for these parameters, known without building it: a scene's meshes
// are counted against the limit before any is built.
double sphere_vertex_count(int segments, int rings);
double icosphere_vertex_count(int subdivisions);
double torus_vertex_count(int segments, int rings);
double cube_vertex_count();
double plane_vertex_count(int subdivisions);

} // namespace shadelab
