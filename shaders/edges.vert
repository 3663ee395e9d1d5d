#version 450
#extension GL_GOOGLE_include_directive : require
// The viewer's "show edges" overlay: the same clip position as every variant's vertex shader, so the
// lines lie exactly on the triangles' edges. Only the position attribute is read, so one shader serves
// every variant's vertex layout.
#include "scene.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    ObjectData object = objects[draw.object];
    gl_Position = frame.view_proj * (object.model * vec4(in_position, 1.0));
}
