// The inputs every variant shares: specialisation constants, the frame's lights and the objects.
// Layouts mirror src/gpu/scene_gpu.h (FrameData, ObjectData).
#include "shared.h"

// A pipeline is specialised to the scene: the light loop has a constant trip count and unrolls,
// and terms that are switched off are not compiled in.
layout(constant_id = SHADELAB_SPEC_LIGHT_COUNT) const int LIGHT_COUNT = 1;
layout(constant_id = SHADELAB_SPEC_TERMS) const int TERMS = SHADELAB_TERM_ALL;
layout(constant_id = SHADELAB_SPEC_BLINN) const bool BLINN = false;
// 1 to 11 where every object's shininess is a whole number from 1 to 1024: the bits of the largest, so
// that specular_power squares that many times and never calls pow; 0 otherwise, and it calls pow
// alone. A test on n in the shader would not do: llvmpipe runs both sides of a branch it cannot prove
// uniform, and an n read from the push constants is not.
layout(constant_id = SHADELAB_SPEC_SHININESS_BITS) const int SHININESS_BITS = 0;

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
// material no storage-buffer read per pixel (Phong's full-screen quad at 800x600: 7.5 ms reading it
// from the objects buffer, 5.8 ms from push constants). A fragment shader still gathers push constants
// lane by lane, which is why the material is baked where it can be (below).
layout(push_constant) uniform DrawData {
    Material material;
    uint object;
} draw;

// The scene's inputs baked into the pipeline (RenderOptions::bake_scene): the eye and the lights
// (SHADELAB_BAKED_FRAME) and the material every object shares (SHADELAB_BAKED_MATERIAL), as
// specialisation constants. lavapipe 22.3 reads a uniform or push constant in a fragment shader lane
// by lane (a gather and a bounds check per component, since it cannot know that lane 0 is active), so
// Phong's 26 per-pixel reads were half of its fragment shader's instructions; baked, they are
// constants. The viewer, whose camera and lights move every frame, reads the buffers instead.
layout(constant_id = SHADELAB_SPEC_BAKED) const int BAKED = 0;
#define SHADELAB_BAKED_FLOAT(name, id) layout(constant_id = id) const float name = 0.0;
SHADELAB_BAKED_FLOAT(BAKED_EYE_X, SHADELAB_SPEC_EYE + 0)
SHADELAB_BAKED_FLOAT(BAKED_EYE_Y, SHADELAB_SPEC_EYE + 1)
SHADELAB_BAKED_FLOAT(BAKED_EYE_Z, SHADELAB_SPEC_EYE + 2)
SHADELAB_BAKED_FLOAT(BAKED_MA_R, SHADELAB_SPEC_MATERIAL + 0)
SHADELAB_BAKED_FLOAT(BAKED_MA_G, SHADELAB_SPEC_MATERIAL + 1)
SHADELAB_BAKED_FLOAT(BAKED_MA_B, SHADELAB_SPEC_MATERIAL + 2)
SHADELAB_BAKED_FLOAT(BAKED_MD_R, SHADELAB_SPEC_MATERIAL + 3)
SHADELAB_BAKED_FLOAT(BAKED_MD_G, SHADELAB_SPEC_MATERIAL + 4)
SHADELAB_BAKED_FLOAT(BAKED_MD_B, SHADELAB_SPEC_MATERIAL + 5)
SHADELAB_BAKED_FLOAT(BAKED_MS_R, SHADELAB_SPEC_MATERIAL + 6)
SHADELAB_BAKED_FLOAT(BAKED_MS_G, SHADELAB_SPEC_MATERIAL + 7)
SHADELAB_BAKED_FLOAT(BAKED_MS_B, SHADELAB_SPEC_MATERIAL + 8)
SHADELAB_BAKED_FLOAT(BAKED_N, SHADELAB_SPEC_MATERIAL + 9)

// Light i's 13 constants, in LightData's order without the unused w of its colours.
#define SHADELAB_BAKED_LIGHT_FLOATS(i) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_PX, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 0) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_PY, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 1) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_PZ, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 2) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_PW, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 3) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_AR, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 4) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_AG, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 5) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_AB, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 6) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_DR, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 7) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_DG, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 8) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_DB, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 9) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_SR, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 10) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_SG, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 11) \
    SHADELAB_BAKED_FLOAT(BAKED_L##i##_SB, SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * i + 12)
SHADELAB_BAKED_LIGHT_FLOATS(0)
SHADELAB_BAKED_LIGHT_FLOATS(1)
SHADELAB_BAKED_LIGHT_FLOATS(2)
SHADELAB_BAKED_LIGHT_FLOATS(3)
SHADELAB_BAKED_LIGHT_FLOATS(4)
SHADELAB_BAKED_LIGHT_FLOATS(5)
SHADELAB_BAKED_LIGHT_FLOATS(6)
SHADELAB_BAKED_LIGHT_FLOATS(7)
#define SHADELAB_BAKED_LIGHT(i) LightData(vec4(BAKED_L##i##_PX, BAKED_L##i##_PY, BAKED_L##i##_PZ, BAKED_L##i##_PW), \
    vec4(BAKED_L##i##_AR, BAKED_L##i##_AG, BAKED_L##i##_AB, 0.0), vec4(BAKED_L##i##_DR, BAKED_L##i##_DG, BAKED_L##i##_DB, 0.0), \
    vec4(BAKED_L##i##_SR, BAKED_L##i##_SG, BAKED_L##i##_SB, 0.0))

// The accessors the model reads through. With the light loop unrolled, i is a constant and the
// switch folds away.
vec3 scene_eye() {
    if ((BAKED & SHADELAB_BAKED_FRAME) != 0) return vec3(BAKED_EYE_X, BAKED_EYE_Y, BAKED_EYE_Z);
    return frame.eye.xyz;
}

LightData scene_light(int i) {
    if ((BAKED & SHADELAB_BAKED_FRAME) != 0) {
        switch (i) {
        case 0: return SHADELAB_BAKED_LIGHT(0);
        case 1: return SHADELAB_BAKED_LIGHT(1);
        case 2: return SHADELAB_BAKED_LIGHT(2);
        case 3: return SHADELAB_BAKED_LIGHT(3);
        case 4: return SHADELAB_BAKED_LIGHT(4);
        case 5: return SHADELAB_BAKED_LIGHT(5);
        case 6: return SHADELAB_BAKED_LIGHT(6);
        case 7: return SHADELAB_BAKED_LIGHT(7);
        }
    }
    return frame.lights[i];
}

// The drawn object's material: pass this to illuminate(). draw.material is the same values, read
// from the push constants.
Material object_material() {
    if ((BAKED & SHADELAB_BAKED_MATERIAL) != 0)
        return Material(vec4(BAKED_MA_R, BAKED_MA_G, BAKED_MA_B, 0.0), vec4(BAKED_MD_R, BAKED_MD_G, BAKED_MD_B, 0.0),
                        vec4(BAKED_MS_R, BAKED_MS_G, BAKED_MS_B, BAKED_N));
    return draw.material;
}
