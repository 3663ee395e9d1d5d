#version 450
#extension GL_GOOGLE_include_directive : require
#include "scene.glsl"
#include "output.glsl"

layout(location = 0) in vec3 in_color;
#ifdef PROBE
layout(location = 1) in vec3 in_position;
layout(location = 2) in vec3 in_normal;
#endif

void main() {
#ifdef PROBE
    probe_begin(gl_FragCoord, in_position, in_normal, scene_eye() - in_position);
#endif
    write_output(in_color, draw.object);
}
