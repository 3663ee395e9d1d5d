// Fragment outputs shared by the variants: the clamped colour, and with WRITE_ID the
// (object + 1, primitive) pair the oracle tests use to know which triangle covers each pixel.
layout(location = 0) out vec4 out_color;
#ifdef WRITE_ID
layout(location = 1) out uvec2 out_id;
#endif

void write_output(vec3 I, uint object) {
    out_color = vec4(clamp(I, 0.0, 1.0), 1.0);
#ifdef WRITE_ID
    out_id = uvec2(object + 1u, uint(gl_PrimitiveID));
#endif
}
