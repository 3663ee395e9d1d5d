#include "shading/oracle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "shading/lighting.h"
#include "shading/probe.h"

namespace shadelab {
namespace {

struct Corner {
    glm::dvec3 object;  // object-space position
    glm::dvec4 clip;
};

std::array<uint32_t, 3> triangle(const Mesh& mesh, uint32_t tri) {
    return {mesh.indices[3 * tri], mesh.indices[3 * tri + 1], mesh.indices[3 * tri + 2]};
}

glm::dvec2 to_pixels(const glm::dvec4& clip, int width, int height) {
    return {(clip.x / clip.w + 1.0) * 0.5 * width, (clip.y / clip.w + 1.0) * 0.5 * height};
}

// What pixel_hit needs of a triangle whatever the pixel, worked out once for all the pixels it may cover.
struct OnScreen {
    std::array<glm::dvec4, 3> clip;
    std::array<glm::dvec2, 3> px;  // framebuffer coordinates
    double area = 0;               // signed, as Vulkan defines it
    bool mirrored = false;
};

// Triangle `tri` of `o` under `mvp` (the view-projection times o.model), or nothing if it crosses the
// eye plane or is degenerate on screen.
std::optional<OnScreen> on_screen(const PreparedObject& o, const glm::dmat4& mvp, int width, int height, uint32_t tri) {
    const auto idx = triangle(o.mesh, tri);
    OnScreen t;
    t.mirrored = o.mirrored;
    for (int i = 0; i < 3; ++i) t.clip[i] = mvp * glm::dvec4(glm::dvec3(o.mesh.positions[idx[i]]), 1.0);
    for (const glm::dvec4& v : t.clip)
        if (v.w <= 0.0) return std::nullopt;  // the GPU clips such triangles; the tests keep geometry in front
    for (int i = 0; i < 3; ++i) t.px[i] = to_pixels(t.clip[i], width, height);
    for (int i = 0; i < 3; ++i) t.area += t.px[i].x * t.px[(i + 1) % 3].y - t.px[(i + 1) % 3].x * t.px[i].y;
    t.area *= -0.5;
    if (t.area == 0.0) return std::nullopt;
    return t;
}

std::optional<PixelHit> hit_on(const OnScreen& t, int width, int height, int x, int y) {
    // Screen-space edge functions, against the signed area's orientation.
    const glm::dvec2 p(x + 0.5, y + 0.5);
    PixelHit hit;
    hit.front = (t.area > 0.0) != t.mirrored;
    const double orient = t.area > 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec2 a = t.px[(i + 1) % 3], b = t.px[(i + 2) % 3];  // the edge opposite vertex i
        const glm::dvec2 e = b - a;
        const double cross = e.x * (p.y - a.y) - e.y * (p.x - a.x);
        hit.edge_px[i] = orient * cross / glm::length(e);
    }

    // Perspective-correct barycentrics: the point sum(b_i c_i) with sum(b_i) = 1 whose projection
    // is the pixel centre. Solving in clip space keeps them exact for any w > 0.
    const std::array<glm::dvec4, 3>& c = t.clip;
    const double nx = p.x / width * 2.0 - 1.0, ny = p.y / height * 2.0 - 1.0;
    glm::dmat3 m;
    for (int i = 0; i < 3; ++i) m[i] = glm::dvec3(c[i].x - nx * c[i].w, c[i].y - ny * c[i].w, 1.0);
    if (std::abs(glm::determinant(m)) < 1e-300) return std::nullopt;
    hit.bary = glm::inverse(m) * glm::dvec3(0, 0, 1);
    const glm::dvec4 clip = hit.bary.x * c[0] + hit.bary.y * c[1] + hit.bary.z * c[2];
    hit.depth = clip.z / clip.w;
    return hit;
}

} // namespace

glm::dmat4 view_projection(const Scene& scene, int width, int height) {
    return projection_matrix(scene.camera, double(width) / double(height)) * view_matrix(scene.camera);
}

std::optional<PixelHit> pixel_hit(const PreparedScene& scene, const glm::dmat4& view_proj, int width, int height, int x, int y,
                                  uint32_t object, uint32_t tri) {
    const PreparedObject& o = scene.objects[object];
    const std::optional<OnScreen> t = on_screen(o, view_proj * o.model, width, height, tri);
    if (!t) return std::nullopt;
    return hit_on(*t, width, height, x, y);
}

glm::dvec3 oracle_color(const PreparedScene& scene, Shading shading, uint32_t terms, const glm::dmat4& view_proj, int width,
                        int height, int x, int y, uint32_t object, uint32_t tri, double terminator) {
    return probe_pixel(scene, shading, terms, view_proj, width, height, x, y, object, tri, terminator).value;
}

Visibility oracle_visibility(const PreparedScene& scene, int width, int height, double margin_px) {
    const size_t count = size_t(width) * size_t(height);
    Visibility v;
    v.ids.assign(count, glm::uvec2(0));
    v.maybe.assign(count, 0);
    v.depth.assign(count, 1.0);
    const glm::dmat4 vp = view_projection(scene.scene, width, height);
    for (uint32_t obj = 0; obj < scene.objects.size(); ++obj) {
        const PreparedObject& o = scene.objects[obj];
        const glm::dmat4 mvp = vp * o.model;
        for (uint32_t tri = 0; tri < o.mesh.triangle_count(); ++tri) {
            const std::optional<OnScreen> t = on_screen(o, mvp, width, height, tri);
            if (!t) continue;  // pixel_hit would find no pixel on it
            // Bounding box of the triangle on screen, widened by a pixel.
            glm::dvec2 lo(1e300), hi(-1e300);
            for (const glm::dvec2& s : t->px) {
                lo = glm::min(lo, s);
                hi = glm::max(hi, s);
            }
            const int x0 = std::max(0, int(std::floor(lo.x)) - 1), x1 = std::min(width - 1, int(std::ceil(hi.x)) + 1);
            const int y0 = std::max(0, int(std::floor(lo.y)) - 1), y1 = std::min(height - 1, int(std::ceil(hi.y)) + 1);
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const std::optional<PixelHit> h = hit_on(*t, width, height, x, y);
                    if (!h || !h->front || h->depth < 0.0 || h->depth > 1.0) continue;
                    const double inside = std::min({h->edge_px.x, h->edge_px.y, h->edge_px.z});
                    const size_t i = size_t(y) * size_t(width) + size_t(x);
                    if (inside >= -margin_px) v.maybe[i] = 1;
                    if (inside > margin_px && h->depth < v.depth[i]) {
                        v.depth[i] = h->depth;
                        v.ids[i] = glm::uvec2(obj + 1, tri);
                    }
                }
        }
    }
    return v;
}

ImageF oracle_image(const PreparedScene& scene, Shading shading, uint32_t terms, int width, int height,
                    const std::vector<glm::uvec2>& ids) {
    ImageF out(width, height, glm::vec4(glm::vec3(scene.scene.background), 1.0f));
    const glm::dmat4 vp = view_projection(scene.scene, width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::uvec2 id = ids[size_t(y) * size_t(width) + size_t(x)];
            if (id.x == 0) continue;
            out.at(x, y) = glm::vec4(glm::vec3(oracle_color(scene, shading, terms, vp, width, height, x, y, id.x - 1, id.y)), 1.0f);
        }
    return out;
}

} // namespace shadelab
