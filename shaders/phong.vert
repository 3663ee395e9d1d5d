#version 450
#extension GL_GOOGLE_include_directive : require
// Phong (and Blinn-Phong) shading: world position and unit world normal per vertex, interpolated;
// the fragment shader renormalises the normal and evaluates the model per pixel.
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;

void main() {
    ObjectData object = objects[draw.object];
    vec4 P = object.model * vec4(in_position, 1.0);
    gl_Position = frame.view_proj * P;
    out_position = P.xyz;
    // Unit length at the vertex, so that interpolation weighs the vertices' directions, not their scale.
    out_normal = safe_normalize(mat3(object.normal_matrix) * in_normal);
}
