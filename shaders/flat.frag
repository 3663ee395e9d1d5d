#version 450
#extension GL_GOOGLE_include_directive : require
#ifdef PROBE
#include "lighting.glsl"
#else
#include "scene.glsl"
#endif
#include "output.glsl"

layout(location = 0) flat in vec3 in_color;
#ifdef PROBE
layout(location = 1) flat in vec3 in_centroid;
layout(location = 2) flat in vec3 in_face_normal;
#endif

void main() {
#ifdef PROBE
    // At the probe pixel, the model once more at the centroid the vertex shader lit, for its terms.
    probe_begin(gl_FragCoord, in_centroid, in_face_normal, scene_eye() - in_centroid);
    if (probe_slot >= 0) illuminate(in_centroid, in_face_normal, object_material());
#endif
    write_output(in_color, draw.object);
}
