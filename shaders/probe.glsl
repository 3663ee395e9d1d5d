// The lighting probe (PROBE variants only): at one pixel, the fragment shader writes what it evaluated
// into a small storage buffer, for `render --probe` and the viewer's probe (src/render/gpu_probe.h
// mirrors the layout). Every other pixel, and every pipeline built without PROBE, writes nothing.
#ifndef SHADELAB_PROBE_GLSL
#define SHADELAB_PROBE_GLSL
#include "shared.h"

struct ProbeLight {
    vec4 l;        // xyz: P to the light as the shader has it (not normalised); w: N.L
    vec4 cosines;  // x: V.R (Phong) or N.H (Blinn-Phong), y: max(x, 0)^n as added (0 where N.L <= 0)
    vec4 ambient;  // rgb: each term as added to the sum (0 where it is off, or N.L <= 0)
    vec4 diffuse;
    vec4 specular;
};

struct ProbeFragment {
    vec4 position;  // xyz: world P (flat: the centroid it was lit at); w: gl_FragCoord.z
    vec4 normal;    // xyz: N as the shader has it, never normalised; w: |N|
    vec4 eye;       // xyz: e = eye - P; w: |e|
    vec4 sum;       // rgb: the unclamped colour (flat: the vertex shader's; Gouraud: interpolated)
    vec4 value;     // rgb: the clamped colour written to the pixel
    uvec4 id;       // x: object, y: gl_PrimitiveID, z: lights recorded
    ProbeLight lights[SHADELAB_MAX_LIGHTS];
};

layout(set = 0, binding = SHADELAB_BINDING_PROBE, std430) buffer Probe {
    ivec4 pixel;  // xy: the probe pixel, from the top-left corner
    uvec4 count;  // x: fragments that reached the pixel (more than SHADELAB_PROBE_FRAGMENTS keeps)
    ProbeFragment fragments[SHADELAB_PROBE_FRAGMENTS];
    vec4 vertex_colors[];  // Gouraud: each vertex's unclamped colour, by gl_VertexIndex
} probe;

// The slot this fragment records into, or -1 away from the probe pixel (and in a vertex shader).
int probe_slot = -1;

// Called first in a PROBE fragment shader: at the probe pixel, takes a slot and records the point.
void probe_begin(vec4 frag_coord, vec3 P, vec3 N, vec3 e) {
    if (ivec2(frag_coord.xy) != probe.pixel.xy) return;
    uint slot = atomicAdd(probe.count.x, 1u);
    if (slot >= uint(SHADELAB_PROBE_FRAGMENTS)) return;
    probe_slot = int(slot);
    probe.fragments[slot].position = vec4(P, frag_coord.z);
    probe.fragments[slot].normal = vec4(N, length(N));
    probe.fragments[slot].eye = vec4(e, length(e));
    probe.fragments[slot].id = uvec4(0u);
}

// One light's part, from illuminate()'s loop.
void probe_light(int i, vec3 l, float NdotL, float base, float power, vec3 ambient, vec3 diffuse, vec3 specular) {
    if (probe_slot < 0) return;
    probe.fragments[probe_slot].lights[i] = ProbeLight(vec4(l, NdotL), vec4(base, power, 0.0, 0.0), vec4(ambient, 0.0),
                                                       vec4(diffuse, 0.0), vec4(specular, 0.0));
    probe.fragments[probe_slot].id.z = uint(i + 1);
}

// From write_output: the sum, the clamped colour and which triangle of which object.
void probe_end(vec3 I, vec3 c, uint object, uint primitive) {
    if (probe_slot < 0) return;
    probe.fragments[probe_slot].sum = vec4(I, 0.0);
    probe.fragments[probe_slot].value = vec4(c, 1.0);
    probe.fragments[probe_slot].id.xy = uvec2(object, primitive);
}
#endif
