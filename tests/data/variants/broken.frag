#version 450
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "output.glsl"

void main() {
    write_output(vec3(undefined_name), 0u);
}
