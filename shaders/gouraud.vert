#version 450
#extension GL_GOOGLE_include_directive : require
// Gouraud shading: the model at each vertex with its vertex normal; the rasteriser interpolates
// the unclamped colour (perspective-correct), and the fragment shader clamps once.
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_color;
#ifdef PROBE
// The pixel's point and normal, for the probe pixel (gouraud.frag); the colour is all that is lit.
layout(location = 1) out vec3 out_position;
layout(location = 2) out vec3 out_normal;
#endif

void main() {
    ObjectData object = objects[draw.object];
    vec4 P = object.model * vec4(in_position, 1.0);
    gl_Position = frame.view_proj * P;
    out_color = illuminate(P.xyz, mat3(object.normal_matrix) * in_normal, object_material());
#ifdef PROBE
    // Every vertex drawn keeps its colour, so that the probe can show its triangle's three.
    probe.vertex_colors[gl_VertexIndex] = vec4(out_color, 1.0);
    out_position = P.xyz;
    out_normal = safe_normalize(mat3(object.normal_matrix) * in_normal);
#endif
}
