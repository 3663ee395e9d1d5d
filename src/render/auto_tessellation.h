// "tessellation": "auto": a primitive's segment count chosen per render from its size on screen and
// the shading variant, so that a scene is modelled no finer than its error target needs.
#pragma once
#include "scene/scene.h"

namespace shadelab {

// The rule. A level L means segments = L and rings = L/2 (sphere, torus), or the icosphere subdivision
// with about the same angle between vertex normals. Two bounds, the larger wins up to a cap:
//  1. Accuracy: a shading variant's RMSE against the analytic reference falls as a power of L,
//     RMSE(L) <= A * L^-q, fitted to the upper envelope of the built-in sphere, ellipsoid and torus scenes
//     (`shadelab compare`, 256x256): flat A 1.07 q 0.82, Gouraud A 3.67 q 1.26, Phong A 5.30 q 1.75,
//     Blinn-Phong A 5.67 q 1.77. The error is set by the angle between neighbouring normals, so it does
//     not depend on the object's size on screen; L = (1.25 A / target)^(1/q), rounded up (the margin
//     covers levels between the measured ones).
//  2. Size: edges shorter than about a pixel cannot change what is drawn much more, so L is capped at
//     2*pi*r (r: the projected radius, in pixels, of the object's bounding sphere), at least 8.
// So an object far away (small r) is capped coarse, and one close by gets what the target asks.
// An object the camera is inside, or behind it, gets the accuracy bound alone. Levels are in [8, 4096].
int auto_level(const Object& object, const Camera& camera, Shading shading, double target_error, int width, int height);

// The projected radius in pixels of the object's bounding sphere (radius 1, or major + minor for a
// torus, times the largest |scale|); 0 when the camera is inside it.
double projected_radius_px(const Object& object, const Camera& camera, int height);

// The scene with every "auto" primitive given its counts for this variant and image size.
Scene resolve_auto_tessellation(const Scene& scene, Shading shading, int width, int height);

} // namespace shadelab
