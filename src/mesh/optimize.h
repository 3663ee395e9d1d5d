// Index and vertex order for a CPU rasteriser's caches: meshoptimizer's vertex cache, overdraw and
// vertex fetch passes, applied once when a mesh is loaded.
#pragma once
#include "mesh/mesh.h"

namespace shadelab {

// Reorders triangles (vertex cache, then overdraw with meshoptimizer's 1.05 threshold) and vertices
// (first use order). The same triangles and vertex values, so the picture does not change; primitive
// IDs and vertex indices do. Needs normals to be filled in or empty.
void optimize_mesh(Mesh& mesh);

} // namespace shadelab
