// Constants shared by the C++ code and the GLSL shaders, so the two cannot drift apart.
#ifndef SHADELAB_SHARED_H
#define SHADELAB_SHARED_H

#define SHADELAB_MAX_LIGHTS 8

// Bits of the TERMS specialisation constant: which terms of the model a pipeline evaluates.
#define SHADELAB_TERM_AMBIENT 1
#define SHADELAB_TERM_DIFFUSE 2
#define SHADELAB_TERM_SPECULAR 4
#define SHADELAB_TERM_ALL 7

// Specialisation constant IDs.
#define SHADELAB_SPEC_LIGHT_COUNT 0
#define SHADELAB_SPEC_TERMS 1
#define SHADELAB_SPEC_BLINN 2
// The scene's inputs baked into a pipeline (RenderOptions::bake_scene, scene.glsl): which parts are
// baked (SHADELAB_BAKED_* bits), then one float per constant ID from SHADELAB_SPEC_EYE on.
#define SHADELAB_SPEC_BAKED 3
#define SHADELAB_SPEC_EYE 4           // x, y, z
#define SHADELAB_SPEC_MATERIAL 7      // ma rgb, md rgb, ms rgb, shininess n
#define SHADELAB_SPEC_LIGHTS 17       // per light: position xyzw, la rgb, ld rgb, ls rgb
#define SHADELAB_SPEC_LIGHT_STRIDE 13
#define SHADELAB_SPEC_END (SHADELAB_SPEC_LIGHTS + SHADELAB_SPEC_LIGHT_STRIDE * SHADELAB_MAX_LIGHTS)
// Baked or not: how many bits specular_power's squaring needs for the scene's shininesses (0: pow).
#define SHADELAB_SPEC_SHININESS_BITS SHADELAB_SPEC_END
// True on the float target: write_output keeps a NaN instead of clamping it to black (output.glsl).
#define SHADELAB_SPEC_KEEP_NAN (SHADELAB_SPEC_SHININESS_BITS + 1)
#define SHADELAB_SPEC_COUNT (SHADELAB_SPEC_KEEP_NAN + 1)
#define SHADELAB_BAKED_FRAME 1        // the eye and the lights
#define SHADELAB_BAKED_MATERIAL 2     // the one material every object has

// Descriptor bindings of set 0.
#define SHADELAB_BINDING_FRAME 0
#define SHADELAB_BINDING_OBJECTS 1
// The lighting probe's storage buffer (shaders/probe.glsl), bound only where a probe is pinned.
#define SHADELAB_BINDING_PROBE 2
// The fragments at the probe pixel that the probe keeps (the nearest is the one drawn).
#define SHADELAB_PROBE_FRAGMENTS 16

// Implicit surfaces of the analytic reference (shaders/reference.*, src/compare/reference.h).
#define SHADELAB_SHAPE_SPHERE 0
#define SHADELAB_SHAPE_TORUS 1
#define SHADELAB_SHAPE_CUBE 2
#define SHADELAB_SHAPE_PLANE 3

// The metrics pass (shaders/metrics*.comp, src/gpu/metrics_pass.h). Every dispatch but the last is
// SHADELAB_METRICS_GROUPS workgroups of SHADELAB_METRICS_GROUP invocations whatever the image size,
// each invocation striding over the pixels, so that each sum is taken in an order fixed by the
// invocation's index, never by the device's threads; the last is one workgroup.
#define SHADELAB_METRICS_GROUP 64
#define SHADELAB_METRICS_GROUPS 64
#define SHADELAB_METRICS_INVOCATIONS (SHADELAB_METRICS_GROUP * SHADELAB_METRICS_GROUPS)
// Its descriptor bindings (set 0): the image and its (object + 1, primitive) IDs, the reference and
// its IDs, the specular-only picture, the heat map it writes, and its two buffers.
#define SHADELAB_METRICS_IMAGE 0
#define SHADELAB_METRICS_IMAGE_IDS 1
#define SHADELAB_METRICS_REFERENCE 2
#define SHADELAB_METRICS_REFERENCE_IDS 3
#define SHADELAB_METRICS_SPECULAR 4
#define SHADELAB_METRICS_HEAT 5
#define SHADELAB_METRICS_PARTIALS 6
#define SHADELAB_METRICS_RESULT 7
// The histogram of pixel errors (image/metrics.h, error_bin): bin 0 holds the errors of exactly 0,
// bin 1 those below 2^SHADELAB_ERROR_BIN_LOWEST, then SHADELAB_ERROR_BIN_STEPS bins to an octave for
// SHADELAB_ERROR_BIN_OCTAVES octaves up to 2, and the last bin the errors of 2 and more.
#define SHADELAB_ERROR_BIN_LOWEST (-16)
#define SHADELAB_ERROR_BIN_OCTAVES 17
#define SHADELAB_ERROR_BIN_STEP_BITS 7
#define SHADELAB_ERROR_BIN_STEPS (1 << SHADELAB_ERROR_BIN_STEP_BITS)
#define SHADELAB_ERROR_BINS (3 + SHADELAB_ERROR_BIN_OCTAVES * SHADELAB_ERROR_BIN_STEPS)

#endif
