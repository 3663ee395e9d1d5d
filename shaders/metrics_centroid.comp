#version 450
#extension GL_GOOGLE_include_directive : require
// The highlight's sums (find_highlight in image/metrics.h): over the covered pixels at or above half
// the peak, which metrics_peak.comp left in total.peak, the intensities and their products with the
// pixel centre. v + v is exact, so `v + v >= peak` is the CPU's `v >= peak / 2` without a rounding.
#include "metrics.glsl"

void main() {
    const float peak = uintBitsToFloat(total.peak);
    dvec3 sums = dvec3(0.0);
    uint pixels = 0u;
    if (peak > 0.0) {
        FOR_EACH_PIXEL(p)
            const float v = intensity(imageLoad(specular, p));
            if (imageLoad(image_ids, p).x != 0u && v + v >= peak) {
                sums += double(v) * dvec3(1.0, double(p.x) + 0.5, double(p.y) + 0.5);
                ++pixels;
            }
        END_EACH_PIXEL
    }
    const uint k = gl_GlobalInvocationID.x;
    partials[k].highlight = dvec4(sums, 0.0);
    partials[k].highlight_pixels = pixels;
}
