#version 450
#extension GL_GOOGLE_include_directive : require
#include "output.glsl"

layout(location = 0) flat in vec3 in_color;
layout(location = 1) flat in uint in_object;

void main() {
    write_output(in_color, in_object);
}
