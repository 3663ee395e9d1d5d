// "detail": "auto": the level of detail of a mesh from a file chosen for the view, so that no more
// triangles are drawn than its geometric error needs. The choice is geometric: the same for every variant.
#pragma once
#include "mesh/bounds.h"
#include "mesh/lod.h"
#include "scene/scene.h"

namespace shadelab {

// A geometric error of `error` object units, in pixels of an image `height` pixels high: times the
// object's largest |scale|, at the depth (along the view direction, at least `near`) of the nearest point
// of the object's bounding sphere `bounds` (object space), where a world unit spans
// height / (2 depth tan(fov_y / 2)) pixels. Infinite, for any error > 0, where the camera is inside
// that sphere: there the mesh is drawn in full.
double error_px(double error, const BoundingSphere& bounds, const Object& object, const Camera& camera, int height);

// The index in chain.levels of the level with the fewest triangles whose error_px is within
// max_error_px: 0 (the authored mesh, whose error is 0) where no other is.
size_t auto_detail_level(const LodChain& chain, const BoundingSphere& bounds, const Object& object, const Camera& camera, int height,
                         double max_error_px);

// The same choice without a chain: the default shares (mesh/lod.h) are simplified from the coarsest
// up, each only when reached, and the first within max_error_px is the level with the fewest triangles
// that is; the authored mesh (share 1) where none is. A small image needs one simplification or two.
LodLevel auto_detail_simplified(const Mesh& authored, const BoundingSphere& bounds, const Object& object, const Camera& camera, int height,
                                double max_error_px);

} // namespace shadelab
