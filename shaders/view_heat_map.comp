#version 450
#extension GL_GOOGLE_include_directive : require
// The viewer's heat map (difference_heatmap in app/view_heatmap.h): every pixel's error of the image
// against the reference, colour only (the viewer draws no IDs), through the viewer's colour scale at
// settings.heat_scale = 1 / the bar's top, into the heat map; and the largest error into total.largest,
// an integer maximum of a non-negative float's bits.
#include "metrics.glsl"

// heat_colour in app/view_heatmap.h: black, purple, red, orange, yellow, white.
vec3 heat_colour(float t) {
    const vec3 stops[6] = vec3[6](vec3(0.0, 0.0, 0.0), vec3(0.35, 0.05, 0.55), vec3(0.85, 0.1, 0.25), vec3(1.0, 0.5, 0.0),
                                  vec3(1.0, 0.9, 0.1), vec3(1.0, 1.0, 1.0));
    if (!(t > 0.0)) return stops[0];
    if (t >= 1.0) return stops[5];
    const float x = t * 5.0;
    const int i = int(x);
    return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
    float largest = 0.0;
    FOR_EACH_PIXEL(i, p)
        const float e = pixel_error(imageLoad(image_color, p), imageLoad(reference_color, p)).e;
        largest = max(largest, e);
        imageStore(heat, p, vec4(heat_colour(e * settings.heat_scale), 1.0));
    END_EACH_PIXEL
    atomicMax(total.largest, floatBitsToUint(largest));
}
