#version 450
// The edges overlay's colour: a light green that shows on dark and on lit surfaces.
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(0.35, 1.0, 0.45, 1.0);
}
