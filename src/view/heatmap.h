// The viewer's difference heat map: the current variant against Phong on a finely tessellated copy of
// the scene, both drawn by the shared renderer, their difference mapped through a colour scale by the
// metrics pass on the device (record_heat_map in gpu/metrics_pass.h) every frame.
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

// Per pixel the error of a against b (pixel_error in image/metrics.h: a NaN or Inf weighs 1), times
// heat_scale(range) and mapped by heat_colour; `largest` returns the largest error. Both images must
// have the same size. What shaders/view_heat_map.comp computes, on the CPU: its oracle.
ImageF difference_heatmap(const ImageF& a, const ImageF& b, float range, float& largest);

} // namespace shadelab
