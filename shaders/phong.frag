#version 450
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "output.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

void main() {
    // Interpolated unit vectors are shorter than unit: renormalise before lighting.
    vec3 N = safe_normalize(in_normal);
    write_output(illuminate(in_position, N, object_material()), draw.object);
}
