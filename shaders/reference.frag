#version 450
#extension GL_GOOGLE_include_directive : require
// The analytic reference, per pixel: the ray from the eye through the pixel centre (through the
// bounding box's interpolated world position) goes to object space by the inverse model matrix, meets
// the exact implicit surface there, and the exact normal (the object-space gradient) goes back by the
// normal matrix. Then the same illuminate() as every variant. Pixels whose ray misses are discarded,
// so coverage is the exact silhouette sampled at pixel centres. src/compare/analytic.cpp is the
// double-precision copy of these intersections, for the test.
#include "lighting.glsl"
#include "output.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) flat in vec3 in_shape;

float torus_distance(vec3 p, float R, float r) {
    return length(vec2(length(p.xz) - R, p.y)) - r;
}

// o, d: the ray in object space, d of unit length; t0, t1: the part of it inside the bounding box.
// On a hit, t is the distance along d and n the (unnormalised) outward object-space normal.
bool intersect(int kind, vec2 param, vec3 o, vec3 d, float t0, float t1, out float t, out vec3 n) {
    if (kind == SHADELAB_SHAPE_SPHERE) {
        float b = dot(o, d);
        vec3 q = o - b * d;  // the ray's closest point to the centre: a stable discriminant
        float disc = 1.0 - dot(q, q);
        if (disc < 0.0) return false;
        t = -b - sqrt(disc);
        n = o + t * d;
        return t > 0.0;
    }
    if (kind == SHADELAB_SHAPE_CUBE) {
        vec3 inv = 1.0 / d;
        vec3 ta = (-1.0 - o) * inv, tb = (1.0 - o) * inv;
        vec3 lo = min(ta, tb), hi = max(ta, tb);
        float tn = max(max(lo.x, lo.y), lo.z), tf = min(min(hi.x, hi.y), hi.z);
        if (tn > tf || tn <= 0.0) return false;
        t = tn;
        n = tn == lo.x ? vec3(-sign(d.x), 0, 0) : tn == lo.y ? vec3(0, -sign(d.y), 0) : vec3(0, 0, -sign(d.z));
        return true;
    }
    if (kind == SHADELAB_SHAPE_PLANE) {
        // One-sided, as the mesh is drawn with back faces culled: seen from +Y only.
        if (o.y <= 0.0 || d.y >= 0.0) return false;
        t = -o.y / d.y;
        vec3 p = o + t * d;
        n = vec3(0, 1, 0);
        return abs(p.x) <= 1.0 && abs(p.z) <= 1.0;
    }
    // Torus: sphere tracing on its exact distance function, inside the box.
    float R = param.x, r = param.y;
    t = t0;
    for (int i = 0; i < 400 && t <= t1; ++i) {
        float dist = torus_distance(o + t * d, R, r);
        if (abs(dist) < 1e-6 * max(t, 1.0)) {
            vec3 p = o + t * d;
            // The gradient: from the nearest point of the tube's centre circle to p.
            vec2 ring = R * normalize(p.xz);
            n = vec3(p.x - ring.x, p.y, p.z - ring.y);
            return true;
        }
        t += dist;
    }
    return false;
}

void main() {
    ObjectData object = objects[draw.object];
    // The inverse of the affine model matrix: transpose(normal_matrix) is the inverse of its 3x3.
    mat3 inv3 = transpose(mat3(object.normal_matrix));
    vec3 translation = object.model[3].xyz;
    vec3 eye = inv3 * (frame.eye.xyz - translation);
    vec3 through = inv3 * (in_position - translation);
    vec3 d = normalize(through - eye);
    float entry = length(through - eye);
    int kind = int(in_shape.x + 0.5);
    float t;
    vec3 n;
    // The box's diagonal bounds how far the ray runs inside it.
    float box = kind == SHADELAB_SHAPE_TORUS ? 2.0 * sqrt(2.0 * (in_shape.y + in_shape.z) * (in_shape.y + in_shape.z) + in_shape.z * in_shape.z) + 0.1 : 4.0;
    if (!intersect(kind, in_shape.yz, eye, d, max(entry - 0.05, 0.0), entry + box, t, n)) discard;
    vec4 P = object.model * vec4(eye + t * d, 1.0);
    vec4 clip = frame.view_proj * P;
    gl_FragDepth = clip.z / clip.w;
    write_output(illuminate(P.xyz, mat3(object.normal_matrix) * n, object_material()), draw.object);
}
