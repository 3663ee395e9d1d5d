#include "render/auto_tessellation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace shadelab {
namespace {

struct PowerLaw {
    double a, q;
};

// Fitted by `shadelab compare` (see the header); each bound lies on or above every measured point.
PowerLaw error_law(Shading s) {
    switch (s) {
    case Shading::Flat: return {1.067, 0.821};
    case Shading::Gouraud: return {3.667, 1.257};
    case Shading::Phong: return {5.295, 1.752};
    case Shading::BlinnPhong: return {5.673, 1.771};
    }
    return {5.295, 1.752};
}

constexpr int kMinLevel = 8;
constexpr int kMaxLevel = 4096;

} // namespace

double projected_radius_px(const Object& o, const Camera& c, int height) {
    const double radius = (o.mesh.primitive == Primitive::Torus ? o.mesh.major + o.mesh.minor : 1.0) *
                          std::max({std::abs(o.scale.x), std::abs(o.scale.y), std::abs(o.scale.z)});
    const double distance = glm::length(o.translate - c.eye);
    if (distance <= radius) return 0;
    // The sphere's angular radius against the vertical field of view: exact for a centred sphere.
    const double angle = std::asin(radius / distance);
    return std::tan(angle) / std::tan(glm::radians(c.fov_y) / 2) * (height / 2.0);
}

int auto_level(const Object& o, const Camera& c, Shading shading, double target_error, int /*width*/, int height) {
    const PowerLaw law = error_law(shading);
    // The fit bounds the measured levels (powers of two); between them a scene's error can sit a little
    // above the line (the torus at L = 25 did by 7%), hence the margin.
    constexpr double kMargin = 1.25;
    const double needed = std::ceil(std::pow(kMargin * law.a / target_error, 1.0 / law.q));
    double level = std::clamp(needed, double(kMinLevel), double(kMaxLevel));
    // Behind the camera counts as far: the direction is not checked, only the distance.
    const double r = projected_radius_px(o, c, height);
    if (r > 0) level = std::min(level, std::max(double(kMinLevel), std::ceil(2 * glm::pi<double>() * r)));
    return int(level);
}

Scene resolve_auto_tessellation(const Scene& scene, Shading shading, int width, int height) {
    Scene out = scene;
    for (Object& o : out.objects) {
        MeshSpec& m = o.mesh;
        if (!m.auto_tessellation) continue;
        const int level = auto_level(o, out.camera, shading, m.target_error, width, height);
        m.segments = level;
        m.rings = std::max(m.primitive == Primitive::Torus ? 3 : 2, level / 2);
        // An icosphere's edges span about 63.4 / 2^s degrees; a level-L sphere's 360 / L.
        if (m.primitive == Primitive::Icosphere)
            m.subdivisions = std::clamp(int(std::ceil(std::log2(level * 63.4 / 360.0))), 0, 8);
    }
    return out;
}

} // namespace shadelab
