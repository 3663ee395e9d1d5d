#include "view/heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "image/metrics.h"

namespace shadelab {

Scene heat_reference_scene(const Scene& scene) {
    Scene ref = scene;
    ref.shading = Shading::Phong;
    for (Object& o : ref.objects) {
        MeshSpec& m = o.mesh;
        switch (m.primitive) {
        case Primitive::Sphere:
        case Primitive::Torus:
            m.segments = std::clamp(m.segments * 4, 256, 1024);
            m.rings = std::clamp(m.rings * 4, 128, 512);
            o.normals = NormalMode::Mesh;  // the analytic normals: what the averaged ones approximate
            break;
        case Primitive::Icosphere:
            m.subdivisions = std::min(m.subdivisions + 2, 6);
            o.normals = NormalMode::Mesh;
            break;
        case Primitive::File:
            // The mesh as authored, as compare's reference of a mesh from a file is.
            m.detail = 1.0;
            m.auto_detail = false;
            break;
        case Primitive::Cube:
        case Primitive::Plane: break;
        }
    }
    return ref;
}

glm::vec3 heat_colour(float t) {
    static const std::array<glm::vec3, 6> stops{{{0, 0, 0}, {0.35f, 0.05f, 0.55f}, {0.85f, 0.1f, 0.25f},
                                                 {1.0f, 0.5f, 0.0f}, {1.0f, 0.9f, 0.1f}, {1, 1, 1}}};
    if (!(t > 0)) return stops[0];
    if (t >= 1) return stops.back();
    const float x = t * float(stops.size() - 1);
    const size_t i = size_t(x);
    return glm::mix(stops[i], stops[i + 1], x - float(i));
}

ImageF difference_heatmap(const ImageF& a, const ImageF& b, float range, float& largest) {
    ImageF out(a.width, a.height, glm::vec4(0, 0, 0, 1));
    largest = 0;
    const float scale = heat_scale(range);
    for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
        const float e = pixel_error(a.pixels[i], b.pixels[i]).e;
        largest = std::max(largest, e);
        out.pixels[i] = glm::vec4(heat_colour(e * scale), 1.0f);
    }
    return out;
}

} // namespace shadelab
