// What a scene is held to around the building of its meshes: their vertices in all, counted before
// any is built, and each object's size in world space, once it is.
#pragma once
#include <glm/glm.hpp>

#include "mesh/mesh.h"
#include "scene/scene.h"

namespace shadelab {

// The vertices a primitive's mesh will have, from its parameters (mesh/primitives.h); a file's is
// known only once it is read.
double primitive_vertex_count(const MeshSpec& spec);

// The radius of the mesh's bounding sphere in world space: the centre of the box around its
// transformed vertices, and the farthest of them from it. 0 for a mesh without vertices.
double world_radius(const Mesh& mesh, const glm::dmat4& model);

} // namespace shadelab
