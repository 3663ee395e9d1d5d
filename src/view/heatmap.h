// The viewer's difference heat map: the current variant against Phong on a finely tessellated copy of
// the scene, both drawn by the shared renderer and read back, mapped through a colour scale.
#pragma once
#include <glm/glm.hpp>

#include "image/image.h"
#include "scene/scene.h"

namespace shadelab {

// The reference: Phong, each primitive tessellated finely with its exact analytic normals (a sphere at
// least 256 x 128, a torus 256 x 128, an icosphere two more subdivisions up to 6); a mesh from a file
// as authored, whatever level of detail is drawn; cubes and planes as they are. Camera, lights and
// materials unchanged.
Scene heat_reference_scene(const Scene& scene);

// The colour scale, t in [0, 1]: black, purple, red, orange, yellow, white (0 is black, so an equal
// pixel looks like an empty background).
glm::vec3 heat_colour(float t);

// Per pixel the largest channel difference |a - b|, divided by `range` and mapped by heat_colour.
// `largest` returns the largest difference found. Both images must have the same size.
ImageF difference_heatmap(const ImageF& a, const ImageF& b, float range, float& largest);

} // namespace shadelab
