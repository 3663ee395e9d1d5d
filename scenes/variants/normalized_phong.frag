#version 450
#extension GL_GOOGLE_include_directive : require
// A user variant for `shadelab compare --variant`: Phong shading whose interpolated normal is
// renormalised only when it has shrunk by more than 1% (a cheap-looking shortcut, to see what it costs
// in error). It takes phong.vert's outputs: world position and unit world normal;
// the object's material is object_material() and its index draw.object (scene.glsl).
#include "lighting.glsl"
#include "output.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

void main() {
    vec3 N = dot(in_normal, in_normal) < 0.98 ? safe_normalize(in_normal) : in_normal;
    write_output(illuminate(in_position, N, object_material()), draw.object);
}
