// The scene's transforms as matrices, in double precision: an object's model and normal matrices, and
// the camera's view and projection.
#pragma once
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace shadelab {

// M = T * Rz * Ry * Rx * S, rotations in degrees.
glm::dmat4 model_matrix(const Object& object);
// The inverse transpose of the upper 3x3: it keeps normals perpendicular to transformed tangents.
glm::dmat3 normal_matrix(const glm::dmat4& model);
// glm::lookAt.
glm::dmat4 view_matrix(const Camera& camera);
// glm::perspective with depth 0..1 and Y flipped, so that image row 0 is the top and world +Y is up.
glm::dmat4 projection_matrix(const Camera& camera, double aspect);

} // namespace shadelab
