#version 450
#extension GL_GOOGLE_include_directive : require
// The error of an image against its reference, on the pixels both cover (compare_images in
// image/metrics.h): each invocation's sums and counts into its partials, each error into the
// histogram, and every pixel's colour into the heat map (heat_map in image/metrics.h).
#include "metrics.glsl"

// Three ramps in turn: black to red, red to yellow, yellow to white at the full scale.
vec4 ramp(float e) {
    const float t = min(e * settings.heat_scale, 1.0) * 3.0;
    return vec4(min(t, 1.0), clamp(t - 1.0, 0.0, 1.0), clamp(t - 2.0, 0.0, 1.0), 1.0);
}

void main() {
    dvec3 squares = dvec3(0.0);
    float largest = 0.0;
    uint compared = 0u, mismatched = 0u, nonfinite = 0u, over_2 = 0u, over_8 = 0u;
    FOR_EACH_PIXEL(p)
        const bool a = imageLoad(image_ids, p).x != 0u, b = imageLoad(reference_ids, p).x != 0u;
        vec4 colour = vec4(0.15, 0.15, 0.15, 1.0);  // covered by neither
        if (a != b) {
            ++mismatched;
            colour = vec4(0.2, 0.4, 1.0, 1.0);
        } else if (a) {
            const PixelError pe = pixel_error(imageLoad(image_color, p), imageLoad(reference_color, p));
            ++compared;
            if (pe.nonfinite) ++nonfinite;
            squares += dvec3(pe.d) * dvec3(pe.d);
            largest = max(largest, pe.e);
            if (pe.e > settings.over_2) ++over_2;
            if (pe.e > settings.over_8) ++over_8;
            atomicAdd(histogram[error_bin(pe.e)], 1u);
            colour = pe.nonfinite ? vec4(1.0, 0.0, 1.0, 1.0) : ramp(pe.e);  // magenta: NaN or Inf, off the scale
        }
        imageStore(heat, p, colour);
    END_EACH_PIXEL
    const uint k = gl_GlobalInvocationID.x;
    partials[k].squares = dvec4(squares, 0.0);
    partials[k].compared = compared;
    partials[k].mismatched = mismatched;
    partials[k].nonfinite = nonfinite;
    partials[k].over_2 = over_2;
    partials[k].over_8 = over_8;
    partials[k].largest = floatBitsToUint(largest);
}
