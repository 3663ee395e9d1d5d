// Fragment outputs shared by the variants: the clamped colour, and with WRITE_ID the
// (object + 1, primitive) pair the oracle tests use to know which triangle covers each pixel; with
// PROBE, the probe pixel's record is finished here (shaders/probe.glsl).
#include "shared.h"

layout(location = 0) out vec4 out_color;
// clamp is min(max(I, 0), 1), and on lavapipe max(NaN, 0) is 0: a NaN would come out black, which no
// test and no user can tell from a shadow. On the float target it is kept, so that render's nan_pixels
// and compare's nonfinite_pixels see it; an 8-bit target cannot hold one, and skips the select.
layout(constant_id = SHADELAB_SPEC_KEEP_NAN) const bool KEEP_NAN = false;
#ifdef WRITE_ID
layout(location = 1) out uvec2 out_id;
#endif
#ifdef PROBE
#include "probe.glsl"
// The fragments that reach the probe pixel are those that pass the depth test when they are shaded, so
// the nearest is always among them. The picture is the same: no variant writes depth or discards.
layout(early_fragment_tests) in;
#endif

void write_output(vec3 I, uint object) {
    vec3 c = clamp(I, 0.0, 1.0);
    if (KEEP_NAN) c = mix(c, I, isnan(I));
    out_color = vec4(c, 1.0);
#ifdef WRITE_ID
    out_id = uvec2(object + 1u, uint(gl_PrimitiveID));
#endif
#ifdef PROBE
    probe_end(I, c, object, uint(gl_PrimitiveID));
#endif
}
