#include "shading/oracle.h"

#include <algorithm>
#include <array>
#include <cmath>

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

} // namespace

glm::dmat4 view_projection(const Scene& scene, int width, int height) {
    return projection_matrix(scene.camera, double(width) / double(height)) * view_matrix(scene.camera);
}

std::optional<PixelHit> pixel_hit(const PreparedScene& scene, const glm::dmat4& view_proj, int width, int height, int x, int y,
                                  uint32_t object, uint32_t tri) {
    const PreparedObject& o = scene.objects[object];
    const auto idx = triangle(o.mesh, tri);
    std::array<glm::dvec4, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = view_proj * o.model * glm::dvec4(glm::dvec3(o.mesh.positions[idx[i]]), 1.0);
    for (const glm::dvec4& v : c)
        if (v.w <= 0.0) return std::nullopt;  // the GPU clips such triangles; the tests keep geometry in front

    // Screen-space edge functions, and the signed area as Vulkan defines it (framebuffer coordinates).
    std::array<glm::dvec2, 3> s;
    for (int i = 0; i < 3; ++i) s[i] = to_pixels(c[i], width, height);
    const glm::dvec2 p(x + 0.5, y + 0.5);
    double area = 0;
    for (int i = 0; i < 3; ++i) area += s[i].x * s[(i + 1) % 3].y - s[(i + 1) % 3].x * s[i].y;
    area *= -0.5;
    if (area == 0.0) return std::nullopt;

    PixelHit hit;
    hit.front = (area > 0.0) != o.mirrored;
    const double orient = area > 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec2 a = s[(i + 1) % 3], b = s[(i + 2) % 3];  // the edge opposite vertex i
        const glm::dvec2 e = b - a;
        const double cross = e.x * (p.y - a.y) - e.y * (p.x - a.x);
        hit.edge_px[i] = orient * cross / glm::length(e);
    }

    // Perspective-correct barycentrics: the point sum(b_i c_i) with sum(b_i) = 1 whose projection
    // is the pixel centre. Solving in clip space keeps them exact for any w > 0.
    const double nx = p.x / width * 2.0 - 1.0, ny = p.y / height * 2.0 - 1.0;
    glm::dmat3 m;
    for (int i = 0; i < 3; ++i) m[i] = glm::dvec3(c[i].x - nx * c[i].w, c[i].y - ny * c[i].w, 1.0);
    if (std::abs(glm::determinant(m)) < 1e-300) return std::nullopt;
    hit.bary = glm::inverse(m) * glm::dvec3(0, 0, 1);
    const glm::dvec4 clip = hit.bary.x * c[0] + hit.bary.y * c[1] + hit.bary.z * c[2];
    hit.depth = clip.z / clip.w;
    return hit;
}

glm::dvec3 oracle_color(const PreparedScene& scene, Shading shading, uint32_t terms, const glm::dmat4& view_proj, int width,
                        int height, int x, int y, uint32_t object, uint32_t tri) {
    return probe_pixel(scene, shading, terms, view_proj, width, height, x, y, object, tri).value;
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
        for (uint32_t tri = 0; tri < o.mesh.triangle_count(); ++tri) {
            // Bounding box of the triangle on screen, widened by a pixel.
            const auto idx = triangle(o.mesh, tri);
            glm::dvec2 lo(1e300), hi(-1e300);
            bool behind = false;
            for (uint32_t i : idx) {
                const glm::dvec4 c = vp * o.model * glm::dvec4(glm::dvec3(o.mesh.positions[i]), 1.0);
                if (c.w <= 0.0) behind = true;
                const glm::dvec2 s = to_pixels(c, width, height);
                lo = glm::min(lo, s);
                hi = glm::max(hi, s);
            }
            if (behind) continue;
            const int x0 = std::max(0, int(std::floor(lo.x)) - 1), x1 = std::min(width - 1, int(std::ceil(hi.x)) + 1);
            const int y0 = std::max(0, int(std::floor(lo.y)) - 1), y1 = std::min(height - 1, int(std::ceil(hi.y)) + 1);
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    const std::optional<PixelHit> h = pixel_hit(scene, vp, width, height, x, y, obj, tri);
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
