// Index and vertex order for a CPU rasteriser's caches: meshoptimizer's vertex cache, overdraw and
// vertex fetch passes, applied once when a mesh is loaded.
#pragma once
#include "mesh/mesh.h"

namespace shadelab {

// Reorders triangles (vertex cache, then overdraw with meshoptimizer's 1.05 threshold) and vertices
// (first use order). The same triangles and vertex values, so the picture does not change; primitive
// IDs and vertex indices do. Needs normals to be filled in or empty.
// Where a vertex is shared by very many triangles (the apex of a fan), the vertex cache pass is a
// spatial sort and then meshoptimizer's FIFO one, linear in any valence; elsewhere its table-driven one.
void optimize_mesh(Mesh& mesh);

// Whether `indices` share their vertices so unevenly that the table-driven pass would cost far more
// than linear time: the squared use counts of the vertices, summed, above 64 a triangle.
bool fans_out(const std::vector<uint32_t>& indices, size_t vertices);

} // namespace shadelab
