#include "view/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtx/rotate_vector.hpp>

#include "render/prepare.h"

namespace shadelab {
namespace {

struct Basis {
    glm::dvec3 forward, right, up;  // unit; up is the camera's true up, perpendicular to forward
};

Basis basis(const Camera& c) {
    Basis b;
    b.forward = glm::normalize(c.target - c.eye);
    b.right = glm::normalize(glm::cross(b.forward, c.up));
    b.up = glm::cross(b.right, b.forward);
    return b;
}

// World units per pixel at `depth` in front of the eye.
double units_per_pixel(const Camera& c, double depth, double height_px) {
    return 2.0 * depth * std::tan(glm::radians(c.fov_y) / 2.0) / std::max(height_px, 1.0);
}

} // namespace

void orbit_camera(Camera& c, double yaw, double pitch) {
    const glm::dvec3 up = glm::normalize(c.up);
    glm::dvec3 offset = glm::rotate(c.eye - c.target, yaw, up);
    // Elevation above the plane perpendicular to up, kept within 1 degree of the poles, where lookAt's
    // basis degenerates.
    const double limit = glm::radians(89.0);
    const double elevation = std::asin(std::clamp(glm::dot(glm::normalize(offset), up), -1.0, 1.0));
    const double wanted = std::clamp(elevation + pitch, -limit, limit);
    const glm::dvec3 right = glm::cross(-offset, up);
    if (glm::length(right) > 0 && wanted != elevation) offset = glm::rotate(offset, elevation - wanted, glm::normalize(right));
    c.eye = c.target + offset;
}

void zoom_camera(Camera& c, double factor) {
    const glm::dvec3 offset = c.eye - c.target;
    const double d = glm::length(offset);
    const double nd = std::clamp(d * factor, 1e-3, 1e4);
    c.eye = c.target + offset * (nd / d);
}

void pan_camera(Camera& c, double dx, double dy, double height_px) {
    const Basis b = basis(c);
    const double k = units_per_pixel(c, glm::length(c.target - c.eye), height_px);
    // The scene follows the mouse, so the camera moves the other way.
    const glm::dvec3 move = -b.right * (dx * k) + b.up * (dy * k);
    c.eye += move;
    c.target += move;
}

bool project_to_pixel(const Camera& c, glm::dvec3 p, double width, double height, glm::dvec2& pixel) {
    const glm::dvec4 clip = projection_matrix(c, width / height) * view_matrix(c) * glm::dvec4(p, 1.0);
    if (clip.w <= 0) return false;
    // The projection already flips Y, so NDC y grows downwards like image rows.
    pixel = {(clip.x / clip.w * 0.5 + 0.5) * width, (clip.y / clip.w * 0.5 + 0.5) * height};
    return true;
}

glm::dvec3 drag_in_view_plane(const Camera& c, glm::dvec3 p, double dx, double dy, double height_px) {
    const Basis b = basis(c);
    const double depth = glm::dot(p - c.eye, b.forward);
    if (depth <= 0) return p;
    const double k = units_per_pixel(c, depth, height_px);
    return p + b.right * (dx * k) - b.up * (dy * k);
}

} // namespace shadelab
