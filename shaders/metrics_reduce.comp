#version 450
#extension GL_GOOGLE_include_directive : require
// The invocations' partials summed into the total, by one workgroup in a fixed order: each invocation
// adds every GROUP-th partial in turn, then a tree halves the group in shared memory. So the same
// partials give the same bits on any device and any number of its threads. The peak, an integer
// maximum taken by metrics_peak.comp, is already in the total and is left as it is.
#include "metrics.glsl"

shared dvec4 squares[SHADELAB_METRICS_GROUP];
shared dvec4 highlight[SHADELAB_METRICS_GROUP];
shared uvec4 counts[SHADELAB_METRICS_GROUP];  // compared, mismatched, nonfinite, over_2
shared uvec3 more[SHADELAB_METRICS_GROUP];    // over_8, highlight pixels, largest

void main() {
    const uint t = gl_LocalInvocationID.x;
    dvec4 s = dvec4(0.0), h = dvec4(0.0);
    uvec4 c = uvec4(0u);
    uvec3 m = uvec3(0u);
    for (uint k = t; k < SHADELAB_METRICS_INVOCATIONS; k += SHADELAB_METRICS_GROUP) {
        s += partials[k].squares;
        h += partials[k].highlight;
        c += uvec4(partials[k].compared, partials[k].mismatched, partials[k].nonfinite, partials[k].over_2);
        m = uvec3(m.x + partials[k].over_8, m.y + partials[k].highlight_pixels, max(m.z, partials[k].largest));
    }
    squares[t] = s;
    highlight[t] = h;
    counts[t] = c;
    more[t] = m;
    for (uint half_size = SHADELAB_METRICS_GROUP / 2; half_size > 0u; half_size /= 2u) {
        barrier();
        if (t < half_size) {
            squares[t] += squares[t + half_size];
            highlight[t] += highlight[t + half_size];
            counts[t] += counts[t + half_size];
            more[t] = uvec3(more[t].xy + more[t + half_size].xy, max(more[t].z, more[t + half_size].z));
        }
    }
    if (t != 0u) return;
    total.squares = squares[0];
    total.highlight = highlight[0];
    total.compared = counts[0].x;
    total.mismatched = counts[0].y;
    total.nonfinite = counts[0].z;
    total.over_2 = counts[0].w;
    total.over_8 = more[0].x;
    total.highlight_pixels = more[0].y;
    total.largest = more[0].z;
}
