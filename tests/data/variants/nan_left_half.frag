#version 450
#extension GL_GOOGLE_include_directive : require
// A broken user variant: Phong, except that on the left half of the image it takes the square root of
// a negative number. write_output must keep that NaN on the float target (clamp alone turns it black
// on lavapipe), and compare must count it and keep the variant out of the recommendation.
#include "lighting.glsl"
#include "output.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

void main() {
    vec3 I = illuminate(in_position, in_normal, object_material());
    if (gl_FragCoord.x < 32.0) I = vec3(sqrt(-1.0 - dot(in_normal, in_normal)));
    write_output(I, draw.object);
}
