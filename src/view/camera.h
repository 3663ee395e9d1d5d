// The viewer's mouse camera: orbit about the target, zoom towards it, pan with it, and dragging a point
// (a light) in the plane of the picture. Plain functions on the scene's Camera, so that what the viewer
// shows is what a saved scene file renders.
#pragma once
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace shadelab {

// Turns the eye about the target: `yaw` radians about the camera's up vector, then `pitch` radians about
// its right vector (positive raises the eye). Distance to the target is kept; the elevation stops
// 1 degree short of the up vector and its opposite.
void orbit_camera(Camera& camera, double yaw, double pitch);

// Multiplies the eye-target distance by `factor` > 0, keeping it within [1e-3, 1e4].
void zoom_camera(Camera& camera, double factor);

// Moves eye and target together so that the point at the target's depth follows the mouse by
// (dx, dy) pixels (x right, y down) in a view `height_px` tall.
void pan_camera(Camera& camera, double dx, double dy, double height_px);

// The pixel (x right, y down, pixel centres at +0.5) where `point` appears in a width x height view;
// false if it is behind the eye.
bool project_to_pixel(const Camera& camera, glm::dvec3 point, double width, double height, glm::dvec2& pixel);

// Moves `point` within the plane through it parallel to the picture, so that its image follows the
// mouse by (dx, dy) pixels in a view `height_px` tall. A point behind the eye does not move.
glm::dvec3 drag_in_view_plane(const Camera& camera, glm::dvec3 point, double dx, double dy, double height_px);

} // namespace shadelab
