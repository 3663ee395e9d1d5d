#version 450
#extension GL_GOOGLE_include_directive : require
// The analytic reference: each object is drawn as a box that bounds its implicit surface, and
// reference.frag casts each pixel's ray at the exact surface. The box's "normal" attribute carries
// the surface: x the kind (SHADELAB_SHAPE_*), y and z its parameters.
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_shape;

layout(location = 0) out vec3 out_position;
layout(location = 1) flat out vec3 out_shape;

void main() {
    ObjectData object = objects[draw.object];
    vec4 P = object.model * vec4(in_position, 1.0);
    gl_Position = frame.view_proj * P;
    out_position = P.xyz;
    out_shape = in_shape;
}
