// THE illumination model, written once. Every variant includes this file; src/shading/lighting.cpp
// mirrors it term for term with the same names, in double precision, as the tests' oracle.
//
//   I = sum over lights of  la*ma + ld*md*max(N.L, 0) + ls*ms*max(V.R, 0)^n,   R = 2(N.L)N - L
//
// with no specular where N.L <= 0. Blinn-Phong (beyond the seed) replaces V.R by N.H, H = normalize(L+V).
// The sum is not clamped here: each variant clamps once, at the end. Blinn-Phong computes its N.L and
// N.H as cosines of vectors it never normalises (cosine(), below); the oracle takes the textbook's
// unit vectors, so the tests check that the two agree.
#include "scene.glsl"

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

// The cosine of the angle between a and b: dot(normalize(a), normalize(b)) with one square root and
// one division where normalising both takes two of each. lavapipe compiles each inversesqrt as a
// vsqrtps and a vdivps, the slowest instructions of a pixel; this way Blinn-Phong's pixel takes two
// divisions instead of four (one for N.L, one for N.H), and square roots for |to_light| and |to_eye|.
// 0 where either is zero, as with safe_normalize().
float cosine(vec3 a, vec3 b) {
    float len2 = dot(a, a) * dot(b, b);
    return len2 > 0.0 ? dot(a, b) * inversesqrt(len2) : 0.0;
}

// P to the light, not normalised. Point: position - P; directional: -direction.
vec3 light_vector(LightData light, vec3 P) {
    return light.position.xyz - P * light.position.w;
}

// The model at world-space point P with normal N, of any length, for one object's material.
vec3 illuminate(vec3 P, vec3 N, Material material) {
    vec3 ma = material.ambient.rgb;
    vec3 md = material.diffuse.rgb;
    vec3 ms = material.specular.rgb;
    float n = material.specular.w;
    // Blinn-Phong reads only the unnormalised vectors (to_eye, to_light, N) and eye_distance, the
    // other variants only the unit ones (V, L, unit_N); with BLINN a constant, what a pipeline does
    // not read is not compiled. The eye's distance is the same for every light, so it is taken once.
    vec3 to_eye = scene_eye() - P;
    float eye_distance = length(to_eye);
    vec3 V = safe_normalize(to_eye);
    vec3 unit_N = safe_normalize(N);
    vec3 I = vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        LightData light = scene_light(i);
        vec3 la = light.ambient.rgb;
        vec3 ld = light.diffuse.rgb;
        vec3 ls = light.specular.rgb;
        vec3 to_light = light_vector(light, P);
        vec3 L = safe_normalize(to_light);
        float NdotL = BLINN ? cosine(N, to_light) : dot(unit_N, L);
        if ((TERMS & SHADELAB_TERM_AMBIENT) != 0)
            I += la * ma;
        if (NdotL > 0.0) {
            if ((TERMS & SHADELAB_TERM_DIFFUSE) != 0)
                I += ld * md * NdotL;
            if ((TERMS & SHADELAB_TERM_SPECULAR) != 0) {
                float base;
                if (BLINN) {
                    // L + V times |to_light| |to_eye|: H's direction without normalising L or V. An eye at P
                    // itself would make it zero where the textbook's H is L, but no pixel is at the eye.
                    vec3 H = eye_distance * to_light + length(to_light) * to_eye;
                    base = cosine(N, H);
                } else {
                    vec3 R = 2.0 * NdotL * unit_N - L;
                    base = dot(V, R);
                }
                I += ls * ms * specular_power(base, n);
            }
        }
    }
    return I;
}
