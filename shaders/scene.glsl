// The inputs every variant shares: specialisation constants, the frame's lights and the objects.
// Layouts mirror src/gpu/scene_gpu.h (FrameData, ObjectData).
#include "shared.h"

// A pipeline is specialised to the scene: the light loop has a constant trip count and unrolls,
// and terms that are switched off are not compiled in.
layout(constant_id = SHADELAB_SPEC_LIGHT_COUNT) const int LIGHT_COUNT = 1;
layout(constant_id = SHADELAB_SPEC_TERMS) const int TERMS = SHADELAB_TERM_ALL;
layout(constant_id = SHADELAB_SPEC_BLINN) const bool BLINN = false;

struct LightData {
    vec4 position;  // w = 1: a point light at xyz; w = 0: a directional light, xyz = -direction
    vec4 ambient;   // la
    vec4 diffuse;   // ld
    vec4 specular;  // ls
};

layout(set = 0, binding = SHADELAB_BINDING_FRAME, std140) uniform FrameData {
    mat4 view_proj;
    vec4 eye;
    LightData lights[SHADELAB_MAX_LIGHTS];
} frame;

struct ObjectData {
    mat4 model;
    mat4 normal_matrix;  // inverse transpose of the model's upper 3x3, computed on the CPU in double
};

layout(set = 0, binding = SHADELAB_BINDING_OBJECTS, std430) readonly buffer Objects {
    ObjectData objects[];
};

struct Material {
    vec4 ambient;   // ma
    vec4 diffuse;   // md
    vec4 specular;  // ms in rgb, shininess n in w
};

// The object being drawn and its material, pushed before each draw (mirrors DrawData in
// src/gpu/scene_gpu.h). Push constants, because they are uniform over the draw: the index needs no
// flat varying, which lavapipe's triangle setup and binning pay for on every triangle, and the
// material no storage-buffer read per pixel, which lavapipe gathers lane by lane (Phong's full-screen
// quad at 800x600: 7.5 ms reading it from the objects buffer, 5.8 ms from push constants).
layout(push_constant) uniform DrawData {
    Material material;
    uint object;
} draw;
