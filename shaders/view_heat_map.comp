#version 450
#extension GL_GOOGLE_include_directive : require
// The viewer's heat map (difference_heatmap in app/view_heatmap.h): every pixel's error of the image
// against the reference, colour only (the viewer draws no IDs), through the viewer's colour scale at
// settings.heat_scale = 1 / the bar's top, into the heat map; and the largest error into total.largest,
// an integer maximum of a non-negative float's bits.
#include "metrics.glsl"

// heat_colour in app/view_heatmap.h: black, purple, red, orange, yellow, white. The stops are chosen by
// selects, not by indexing an array, which lavapipe keeps in memory and reads lane by lane (it took
// three fifths of the pass at 1024x720).
vec3 heat_colour(float t) {
    if (!(t > 0.0)) return vec3(0.0);
    if (t >= 1.0) return vec3(1.0);
    const float x = t * 5.0;
    const int i = int(x);
    const vec3 s1 = vec3(0.35, 0.05, 0.55), s2 = vec3(0.85, 0.1, 0.25), s3 = vec3(1.0, 0.5, 0.0), s4 = vec3(1.0, 0.9, 0.1);
    const vec3 low = i == 0 ? vec3(0.0) : i == 1 ? s1 : i == 2 ? s2 : i == 3 ? s3 : s4;
    const vec3 high = i == 0 ? s1 : i == 1 ? s2 : i == 2 ? s3 : i == 3 ? s4 : vec3(1.0);
    return mix(low, high, x - float(i));
}

void main() {
    float largest = 0.0;
    FOR_EACH_PIXEL(p)
        const float e = pixel_error(imageLoad(image_color, p), imageLoad(reference_color, p)).e;
        largest = max(largest, e);
        imageStore(heat, p, vec4(heat_colour(e * settings.heat_scale), 1.0));
    END_EACH_PIXEL
    atomicMax(total.largest, floatBitsToUint(largest));
}
