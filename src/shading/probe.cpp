#include "shading/probe.h"

#include <optional>

#include "shading/oracle.h"

namespace shadelab {

PixelProbe probe_pixel(const PreparedScene& scene, Shading shading, uint32_t terms, const glm::dmat4& view_proj, int width, int height,
                       int x, int y, uint32_t object, uint32_t tri) {
    PixelProbe out;
    out.object = object;
    out.triangle = tri;
    out.shading = shading;
    const PreparedObject& o = scene.objects[object];
    const std::array<uint32_t, 3> idx = {o.mesh.indices[3 * tri], o.mesh.indices[3 * tri + 1], o.mesh.indices[3 * tri + 2]};
    const std::vector<ShadeLight> lights = shade_lights(scene.scene.lights);
    const glm::dvec3 eye = scene.scene.camera.eye;
    const bool blinn = shading == Shading::BlinnPhong;
    std::array<glm::dvec3, 3> N;
    for (int i = 0; i < 3; ++i) {
        out.corners[size_t(i)] = glm::dvec3(o.model * glm::dvec4(glm::dvec3(o.mesh.positions[idx[size_t(i)]]), 1.0));
        N[size_t(i)] = safe_normalize(o.normal_matrix * glm::dvec3(o.mesh.normals[idx[size_t(i)]]));
    }
    const std::optional<PixelHit> hit = pixel_hit(scene, view_proj, width, height, x, y, object, tri);
    if (hit) out.bary = hit->bary;
    const glm::dvec3& b = out.bary;

    if (shading == Shading::Flat) {
        // One face normal from the CCW winding, the model once at the centroid.
        const glm::dvec3 p0(o.mesh.positions[idx[0]]), p1(o.mesh.positions[idx[1]]), p2(o.mesh.positions[idx[2]]);
        out.face_normal = safe_normalize(o.normal_matrix * safe_normalize(glm::cross(p1 - p0, p2 - p0)));
        out.centroid = glm::dvec3(o.model * glm::dvec4((p0 + p1 + p2) / 3.0, 1.0));
        out.evaluations.push_back(evaluate(out.centroid, out.face_normal, eye, lights, o.material, false, terms));
        out.sum = out.evaluations[0].sum;
    } else if (shading == Shading::Gouraud) {
        // The model per vertex, the unclamped colours interpolated.
        for (int i = 0; i < 3; ++i) {
            out.evaluations.push_back(evaluate(out.corners[size_t(i)], N[size_t(i)], eye, lights, o.material, false, terms));
            out.sum += b[i] * out.evaluations.back().sum;
        }
    } else {
        const glm::dvec3 P = b.x * out.corners[0] + b.y * out.corners[1] + b.z * out.corners[2];
        out.interpolated_normal = b.x * N[0] + b.y * N[1] + b.z * N[2];
        out.evaluations.push_back(evaluate(P, safe_normalize(out.interpolated_normal), eye, lights, o.material, blinn, terms));
        out.sum = out.evaluations[0].sum;
    }
    out.value = glm::clamp(out.sum, 0.0, 1.0);
    return out;
}

} // namespace shadelab
