#include "render/auto_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/prepare.h"

namespace shadelab {

double error_px(double error, const BoundingSphere& bounds, const Object& object, const Camera& camera, int height) {
    if (!(error > 0)) return 0;
    const double scale = std::max({std::abs(object.scale.x), std::abs(object.scale.y), std::abs(object.scale.z)});
    const glm::dvec3 center = glm::dvec3(model_matrix(object) * glm::dvec4(bounds.center, 1.0));
    const double radius = bounds.radius * scale;
    if (glm::length(center - camera.eye) <= radius) return std::numeric_limits<double>::infinity();
    const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    const double depth = std::max(glm::dot(center - camera.eye, forward) - radius, camera.near);
    return error * scale * height / (2.0 * depth * std::tan(glm::radians(camera.fov_y) / 2.0));
}

size_t auto_detail_level(const LodChain& chain, const BoundingSphere& bounds, const Object& object, const Camera& camera, int height,
                         double max_error_px) {
    size_t best = 0;
    for (size_t i = 1; i < chain.levels.size(); ++i) {
        const LodLevel& level = chain.levels[i];
        if (error_px(level.error, bounds, object, camera, height) > max_error_px) continue;
        if (level.mesh.triangle_count() < chain.levels[best].mesh.triangle_count()) best = i;
    }
    return best;
}

LodLevel auto_detail_simplified(const Mesh& authored, const BoundingSphere& bounds, const Object& object, const Camera& camera, int height,
                                double max_error_px) {
    std::vector<double> shares = default_detail_shares();
    if (std::isinf(error_px(1.0, bounds, object, camera, height))) shares = {1.0};  // the camera is inside
    std::sort(shares.begin(), shares.end());
    for (double share : shares) {
        if (share < 1.0 && double(authored.triangle_count()) * share < kFewestLevelTriangles) continue;
        LodLevel level = simplify_to(authored, share);
        if (error_px(level.error, bounds, object, camera, height) <= max_error_px) return level;
    }
    return simplify_to(authored, 1.0);
}

} // namespace shadelab
