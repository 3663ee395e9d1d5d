#version 450
#extension GL_GOOGLE_include_directive : require
// Gouraud shading: the model at each vertex with its vertex normal; the rasteriser interpolates
// the unclamped colour (perspective-correct), and the fragment shader clamps once.
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_color;

void main() {
    ObjectData object = objects[draw.object];
    vec4 P = object.model * vec4(in_position, 1.0);
    gl_Position = frame.view_proj * P;
    out_color = illuminate(P.xyz, mat3(object.normal_matrix) * in_normal, object_material());
}
