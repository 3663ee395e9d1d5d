// The analytic reference of `shadelab compare`: implicit surfaces (sphere, icosphere, ellipsoid, torus,
// cube, plane, under any affine transform) ray-cast per pixel on the GPU (shaders/reference.*), and
// the same ray-cast in double precision on the CPU, which the tests hold the GPU to.
#pragma once
#include "render/renderer.h"

namespace shadelab {

// True if every object is a primitive with an exact implicit form (no OBJ file).
bool has_analytic_form(const Scene& scene);

// The scene drawn as the reference draws it: each object's mesh replaced by a box that bounds its
// surface, whose normal attribute carries (SHADELAB_SHAPE_*, parameter, parameter). Requires
// has_analytic_form(prepared.scene).
PreparedScene reference_scene(const PreparedScene& prepared);

// Options that render reference_scene() through the ordinary Renderer: the reference shaders in place
// of the variant's, with the model of `variant` (Blinn-Phong's half vector for blinn-phong, Phong's
// reflection vector otherwise).
RenderOptions reference_options(RenderOptions options, Shading variant);

// The CPU copy: the colour at each pixel centre of the exact surface, in double precision, clamped,
// and the coverage (1 where some surface is hit). Background where nothing is hit.
struct CpuReference {
    ImageF color;
    std::vector<uint8_t> coverage;
};
CpuReference cpu_reference(const PreparedScene& prepared, Shading variant, uint32_t terms, int width, int height);

} // namespace shadelab
