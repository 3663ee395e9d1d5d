#version 450
#extension GL_GOOGLE_include_directive : require
#include "scene.glsl"
#include "output.glsl"

layout(location = 0) flat in vec3 in_color;

void main() {
    write_output(in_color, draw.object);
}
