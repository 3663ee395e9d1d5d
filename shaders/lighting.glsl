// THE illumination model, written once. Every variant includes this file; src/shading/lighting.cpp
// mirrors it term for term with the same names, in double precision, as the tests' oracle.
//
//   I = sum over lights of  la*ma + ld*md*max(N.L, 0) + ls*ms*max(V.R, 0)^n,   R = 2(N.L)N - L
//
// with no specular where N.L <= 0. Blinn-Phong (beyond the seed) replaces V.R by N.H, H = normalize(L+V).
// The sum is not clamped here: each variant clamps once, at the end. The shader takes its cosines
// from vectors it never normalises (illuminate(), below); the oracle takes the textbook's unit
// vectors, so the tests check that the two agree.
#include "scene.glsl"
#ifdef PROBE
#include "probe.glsl"
#endif

// normalize() of a zero vector is undefined in GLSL (NaN on most drivers); a zero vector stays zero,
// so a degenerate normal or a light at the surface point lights with ambient only instead of NaN.
vec3 safe_normalize(vec3 v) {
    float len2 = dot(v, v);
    return len2 > 0.0 ? v * inversesqrt(len2) : vec3(0.0);
}

// max(x, 0)^n. GLSL's pow is undefined for x < 0 and for 0^0, so x <= 0 (and NaN) gives 0 without it.
// A whole n up to 1024, the usual shininess, is raised by repeated squaring. lavapipe computes pow
// as exp2(n * log2(x)), a division and two polynomials that were a third of a baked Phong pixel;
// with n baked into the pipeline (object_material()) the loop below folds to log2(n) + popcount(n)
// multiplications. Which of the two a pipeline compiles, and how many bits the loop has, is the
// scene's (SHININESS_BITS), so a baked and a reading pipeline compute the same products and draw the
// same bytes. The oracle's std::pow is the exact value these approximate (to n float roundings,
// under 1e-4 at n = 1024).
float specular_power(float x, float n) {
    if (!(x > 0.0)) return 0.0;
    if (SHININESS_BITS == 0) return pow(x, n);
    uint k = uint(n);
    float power = 1.0;
    float square = x;  // x^(2^bit)
    for (int bit = 0; bit < SHININESS_BITS; ++bit) {  // at most 11 bits: up to 1024 = 2^10
        power *= (k & (1u << bit)) != 0u ? square : 1.0;  // a select: an if would push a mask per bit
        square *= square;
    }
    return power;
}

// P to the light, not normalised. Point: position - P; directional: -direction.
vec3 light_vector(LightData light, vec3 P) {
    return light.position.xyz - P * light.position.w;
}

// x where it is positive, 1 elsewhere (zero, or NaN): a denominator that is safe to divide by. Each
// cosine below is zero over zero where a length is zero (N.l is 0 where |N||l| is), so with this it
// comes out 0, not NaN.
float divisor(float x) {
    return x > 0.0 ? x : 1.0;
}

// The model at world-space point P with normal N, of any length, for one object's material.
//
// The cosines come from dot products of vectors that are never normalised: with l the vector to the
// light and e the vector to the eye,
//   N.L = (N.l) / (|N||l|)
//   V.R = (2 (N.l)(N.e) - (l.e)(N.N)) / ((N.N) |l||e|)   (R = 2(N.L)N - L, expanded)
//   N.H = (N.h) / (|N||h|),  h = |e| l + |l| e              (|l||e| (L + V))
// lavapipe compiles a division and a square root to its slowest instructions (vdivps, vsqrtps; an
// inversesqrt is one of each). Normalising N, V and L took three of each for a one-light pixel.
// Phong's two cosines share one division, so it takes one, and two square roots; Blinn-Phong takes
// two divisions and four square roots, as before. Where |N|, |l| or |e| is zero (a degenerate
// normal, a light or the eye at P) the cosines that need it are 0, as normalising the zero vector to
// zero made them: ambient only, or no specular. (No pixel is at the eye, and a vertex there has only
// triangles seen edge-on.)
vec3 illuminate(vec3 P, vec3 N, Material material) {
    vec3 ma = material.ambient.rgb;
    vec3 md = material.diffuse.rgb;
    vec3 ms = material.specular.rgb;
    float n = material.specular.w;
    const bool specular = (TERMS & SHADELAB_TERM_SPECULAR) != 0;
    vec3 e = scene_eye() - P;
    float NN = dot(N, N);
    float ee = dot(e, e);
    float Ne = dot(N, e);
    // With one light, |N||l| and |l||e| are a square root each; with more, |N| and |e| are taken
    // once and |l| once a light. LIGHT_COUNT and BLINN are constants: what a pipeline does not use
    // (Blinn-Phong reads |e| and |l| but not |l||e|) is not compiled.
    const bool one = LIGHT_COUNT == 1;
    float N_len = sqrt(NN);
    float e_len = sqrt(ee);
    vec3 I = vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        LightData light = scene_light(i);
        vec3 la = light.ambient.rgb;
        vec3 ld = light.diffuse.rgb;
        vec3 ls = light.specular.rgb;
        vec3 l = light_vector(light, P);
        float ll = dot(l, l);
        float Nl = dot(N, l);
        float l_len = sqrt(ll);
        float N_l = one ? sqrt(NN * ll) : N_len * l_len;  // |N||l|
        float l_e = one ? sqrt(ll * ee) : l_len * e_len;  // |l||e|
        float NdotL, base;
        if (BLINN) {
            // Two divisions. Sharing one, or |e| h (a square root fewer), measured no faster, and
            // |N||e h| overflows a float in scenes a thousand times smaller (10^6 units, not 10^9).
            vec3 h = e_len * l + l_len * e;
            NdotL = Nl / divisor(N_l);
            base = dot(N, h) / divisor(sqrt(NN * dot(h, h)));
        } else {
            // One division for both (for N.L alone where no specular is drawn).
            float below = specular ? divisor(NN * l_e) : 1.0;
            float reciprocal = 1.0 / (divisor(N_l) * below);
            NdotL = Nl * below * reciprocal;
            base = (2.0 * Nl * Ne - dot(l, e) * NN) * divisor(N_l) * reciprocal;
        }
        if ((TERMS & SHADELAB_TERM_AMBIENT) != 0)
            I += la * ma;
        if (NdotL > 0.0) {
            if ((TERMS & SHADELAB_TERM_DIFFUSE) != 0)
                I += ld * md * NdotL;
            if (specular)
                I += ls * ms * specular_power(base, n);
        }
#ifdef PROBE
        {
            // What the lines above added, for the probe pixel (shaders/probe.glsl); elsewhere nothing.
            bool probe_lit = NdotL > 0.0;
            float probe_power = probe_lit && specular ? specular_power(base, n) : 0.0;
            probe_light(i, l, NdotL, base, probe_power, (TERMS & SHADELAB_TERM_AMBIENT) != 0 ? la * ma : vec3(0.0),
                        probe_lit && (TERMS & SHADELAB_TERM_DIFFUSE) != 0 ? ld * md * NdotL : vec3(0.0), ls * ms * probe_power);
        }
#endif
    }
    return I;
}
