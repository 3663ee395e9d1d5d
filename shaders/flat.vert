#version 450
#extension GL_GOOGLE_include_directive : require
// Flat shading: one face normal per triangle, the model evaluated at the triangle's centroid.
// Each triangle's provoking (first) vertex is its own and carries its face normal and centroid
// (flat_mesh in src/gpu/scene_gpu.h); the fragment shader takes that vertex's colour unchanged.
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_face_normal;
layout(location = 2) in vec3 in_centroid;

layout(location = 0) flat out vec3 out_color;
#ifdef PROBE
// Where the colour was lit, for the probe pixel (flat.frag).
layout(location = 1) flat out vec3 out_centroid;
layout(location = 2) flat out vec3 out_face_normal;
#endif

void main() {
    ObjectData object = objects[draw.object];
    gl_Position = frame.view_proj * (object.model * vec4(in_position, 1.0));
    vec3 C = (object.model * vec4(in_centroid, 1.0)).xyz;
    out_color = illuminate(C, mat3(object.normal_matrix) * in_face_normal, object_material());
#ifdef PROBE
    out_centroid = C;
    out_face_normal = mat3(object.normal_matrix) * in_face_normal;
#endif
}
