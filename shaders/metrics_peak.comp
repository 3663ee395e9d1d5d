#version 450
#extension GL_GOOGLE_include_directive : require
// The highlight's peak (find_highlight in image/metrics.h): the largest intensity of the specular-only
// picture on the pixels the image covers. A float's bits order as the float does when it is not
// negative, so the largest is an integer maximum, whatever order the invocations come in.
#include "metrics.glsl"

void main() {
    float peak = 0.0;
    FOR_EACH_PIXEL(p)
        if (imageLoad(image_ids, p).x != 0u) peak = max(peak, intensity(imageLoad(specular, p)));
    END_EACH_PIXEL
    atomicMax(total.peak, floatBitsToUint(peak));
}
