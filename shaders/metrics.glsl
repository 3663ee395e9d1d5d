// What the metrics pass's shaders share (src/gpu/metrics_pass.h): their bindings and push constants,
// the sums each invocation leaves, and a pixel's error and intensity, computed in float32 exactly as
// image/metrics.cpp computes them on the CPU, so that a pixel on a threshold falls on the same side.
#include "shared.h"

layout(local_size_x = SHADELAB_METRICS_GROUP) in;

layout(set = 0, binding = SHADELAB_METRICS_IMAGE, rgba32f) uniform readonly image2D image_color;
layout(set = 0, binding = SHADELAB_METRICS_IMAGE_IDS, rg32ui) uniform readonly uimage2D image_ids;
layout(set = 0, binding = SHADELAB_METRICS_REFERENCE, rgba32f) uniform readonly image2D reference_color;
layout(set = 0, binding = SHADELAB_METRICS_REFERENCE_IDS, rg32ui) uniform readonly uimage2D reference_ids;
layout(set = 0, binding = SHADELAB_METRICS_SPECULAR, rgba32f) uniform readonly image2D specular;
layout(set = 0, binding = SHADELAB_METRICS_HEAT, rgba8) uniform writeonly image2D heat;

// MetricSums in gpu/metrics_pass.h. Sums of squares and of intensities are doubles: a float32's square
// or its product with a pixel coordinate is exact in a double, so only the additions round.
struct Sums {
    dvec4 squares;    // the squared error summed per channel: r, g, b (w is 0)
    dvec4 highlight;  // over the highlight's pixels: intensity, intensity * x, intensity * y (w is 0)
    uint compared, mismatched, nonfinite, over_2;
    uint over_8, highlight_pixels, largest, peak;  // largest and peak: the bits of non-negative floats
};
layout(set = 0, binding = SHADELAB_METRICS_PARTIALS, std430) buffer Partials { Sums partials[]; };
layout(set = 0, binding = SHADELAB_METRICS_RESULT, std430) buffer Result {
    Sums total;
    uint histogram[SHADELAB_ERROR_BINS];
};

layout(push_constant) uniform Settings {
    uint width, height;
    uvec2 step;            // SHADELAB_METRICS_INVOCATIONS pixels on: (its remainder, its whole rows) of a width
    float over_2, over_8;  // the thresholds of the counts (kOver2, kOver8 in image/metrics.h)
    float heat_scale;      // 1 / the heat map's full scale
} settings;

// Invocation k visits pixels k, k + INVOCATIONS, k + 2 INVOCATIONS, ... in that order, row by row;
// each next pixel stepped from the last by settings.step (INVOCATIONS as whole rows and the rest),
// not divided out of its index.
uvec2 first_pixel() { return uvec2(gl_GlobalInvocationID.x % settings.width, gl_GlobalInvocationID.x / settings.width); }
uvec2 next_pixel(uvec2 p) {
    p += settings.step;
    return p.x >= settings.width ? uvec2(p.x - settings.width, p.y + 1u) : p;
}
#define FOR_EACH_PIXEL(p) \
    for (uvec2 pixel_ = first_pixel(); pixel_.y < settings.height; pixel_ = next_pixel(pixel_)) { \
        const ivec2 p = ivec2(pixel_);
#define END_EACH_PIXEL }

// A subnormal read as 0, as the CPU does: whether a device flushes them is its own choice
// (shaderDenormFlushToZeroFloat32), so neither side keeps one.
float flushed(float x) {
    const float smallest = uintBitsToFloat(0x00800000u);  // FLT_MIN
    return abs(x) < smallest ? 0.0 : x;
}
vec3 flushed(vec3 x) { return vec3(flushed(x.r), flushed(x.g), flushed(x.b)); }

bool finite(vec3 c) { return !any(isnan(c)) && !any(isinf(c)); }

// pixel_error in image/metrics.h: a NaN or Inf in either picture weighs 1 in every channel; else the
// absolute difference per channel, at most FLT_MAX; the error is its largest channel.
struct PixelError {
    vec3 d;
    float e;
    bool nonfinite;
};
PixelError pixel_error(vec4 a, vec4 b) {
    const float largest = uintBitsToFloat(0x7f7fffffu);  // FLT_MAX
    PixelError p;
    p.nonfinite = !finite(a.rgb) || !finite(b.rgb);
    p.d = p.nonfinite ? vec3(1.0) : min(flushed(abs(flushed(a.rgb) - flushed(b.rgb))), vec3(largest));
    p.e = max(max(p.d.r, p.d.g), p.d.b);
    return p;
}

// intensity in image/metrics.h: the largest channel, 0 for a pixel with NaN or Inf or below 0.
float intensity(vec4 c) { return finite(c.rgb) ? max(flushed(max(max(c.r, c.g), c.b)), 0.0) : 0.0; }

// error_bin in image/metrics.h, for an error from pixel_error (finite, 0 or at least FLT_MIN).
uint error_bin(float e) {
    if (e == 0.0) return 0u;
    const uint bits = floatBitsToUint(e);
    const int octave = int(bits >> 23) - 127 - SHADELAB_ERROR_BIN_LOWEST;
    if (octave < 0) return 1u;
    if (octave >= SHADELAB_ERROR_BIN_OCTAVES) return uint(SHADELAB_ERROR_BINS - 1);
    return 2u + uint(octave) * uint(SHADELAB_ERROR_BIN_STEPS) + ((bits >> (23 - SHADELAB_ERROR_BIN_STEP_BITS)) & uint(SHADELAB_ERROR_BIN_STEPS - 1));
}
