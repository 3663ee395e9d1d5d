#version 450
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "output.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

void main() {
#ifdef PROBE
    probe_begin(gl_FragCoord, in_position, in_normal, scene_eye() - in_position);
#endif
    // Interpolated unit vectors are shorter than unit; illuminate() divides their length out.
    write_output(illuminate(in_position, in_normal, object_material()), draw.object);
}
