#include "compare/reference.h"

#include <cmath>
#include <limits>
#include <optional>

#include "gpu/shaders.h"
#include "mesh/primitives.h"
#include "shading/lighting.h"
#include "shading/oracle.h"
#include "util/error.h"

namespace shadelab {
namespace {

// The box around the object-space surface, slightly larger so that no pixel whose ray grazes the
// surface falls outside it; and the surface's code and parameters.
struct Shape {
    int kind = SHADELAB_SHAPE_SPHERE;
    glm::dvec3 half{1.02};
    double major = 0, minor = 0;
};

Shape shape_of(const MeshSpec& spec) {
    Shape s;
    switch (spec.primitive) {
    case Primitive::Sphere:
    case Primitive::Icosphere: break;
    case Primitive::Cube: s.kind = SHADELAB_SHAPE_CUBE; break;
    case Primitive::Plane:
        s.kind = SHADELAB_SHAPE_PLANE;
        s.half = {1.02, 0.02, 1.02};
        break;
    case Primitive::Torus:
        s.kind = SHADELAB_SHAPE_TORUS;
        s.major = spec.major;
        s.minor = spec.minor;
        s.half = glm::dvec3(spec.major + spec.minor, spec.minor, spec.major + spec.minor) * 1.02;
        break;
    case Primitive::File: throw InputError("internal: an OBJ mesh has no analytic reference");
    }
    return s;
}

double torus_distance(const glm::dvec3& p, double R, double r) {
    return glm::length(glm::dvec2(glm::length(glm::dvec2(p.x, p.z)) - R, p.y)) - r;
}

// The double-precision copy of reference.frag's intersect(): o, d in object space, d unit.
std::optional<std::pair<double, glm::dvec3>> intersect(const Shape& s, const glm::dvec3& o, const glm::dvec3& d) {
    if (s.kind == SHADELAB_SHAPE_SPHERE) {
        const double b = glm::dot(o, d);
        const glm::dvec3 q = o - b * d;
        const double disc = 1.0 - glm::dot(q, q);
        if (disc < 0) return std::nullopt;
        const double t = -b - std::sqrt(disc);
        if (t <= 0) return std::nullopt;
        return std::pair{t, o + t * d};
    }
    if (s.kind == SHADELAB_SHAPE_CUBE) {
        double tn = -std::numeric_limits<double>::infinity(), tf = std::numeric_limits<double>::infinity();
        int axis = 0;
        for (int a = 0; a < 3; ++a) {
            if (d[a] == 0) {
                if (std::abs(o[a]) > 1) return std::nullopt;
                continue;
            }
            double t0 = (-1 - o[a]) / d[a], t1 = (1 - o[a]) / d[a];
            if (t0 > t1) std::swap(t0, t1);
            if (t0 > tn) tn = t0, axis = a;
            tf = std::min(tf, t1);
        }
        if (tn > tf || tn <= 0) return std::nullopt;
        glm::dvec3 n(0);
        n[axis] = d[axis] > 0 ? -1 : 1;
        return std::pair{tn, n};
    }
    if (s.kind == SHADELAB_SHAPE_PLANE) {
        if (o.y <= 0 || d.y >= 0) return std::nullopt;
        const double t = -o.y / d.y;
        const glm::dvec3 p = o + t * d;
        if (std::abs(p.x) > 1 || std::abs(p.z) > 1) return std::nullopt;
        return std::pair{t, glm::dvec3(0, 1, 0)};
    }
    // Torus: sphere tracing on the exact distance, to a far tighter tolerance than the GPU's.
    double t = 0;
    const double far = glm::length(o) + 4 * (s.major + s.minor);
    for (int i = 0; i < 100000 && t <= far; ++i) {
        const double dist = torus_distance(o + t * d, s.major, s.minor);
        if (std::abs(dist) < 1e-12) {
            const glm::dvec3 p = o + t * d;
            const glm::dvec2 ring = s.major * glm::normalize(glm::dvec2(p.x, p.z));
            return std::pair{t, glm::dvec3(p.x - ring.x, p.y, p.z - ring.y)};
        }
        t += dist;
    }
    return std::nullopt;
}

} // namespace

bool has_analytic_form(const Scene& scene) {
    for (const Object& o : scene.objects)
        if (o.mesh.primitive == Primitive::File) return false;
    return true;
}

PreparedScene reference_scene(const PreparedScene& prepared) {
    PreparedScene out = prepared;
    for (size_t i = 0; i < out.objects.size(); ++i) {
        const Shape s = shape_of(prepared.scene.objects[i].mesh);
        Mesh box = make_cube();
        for (glm::vec3& p : box.positions) p *= glm::vec3(s.half);
        for (glm::vec3& n : box.normals) n = glm::vec3(float(s.kind), float(s.major), float(s.minor));
        out.objects[i].mesh = std::move(box);
    }
    return out;
}

RenderOptions reference_options(RenderOptions options, Shading variant) {
    options.shading = variant == Shading::BlinnPhong ? Shading::BlinnPhong : Shading::Phong;
    const auto vert = builtin_spirv("reference.vert");
    const auto frag = builtin_spirv(options.write_ids ? "reference.frag:WRITE_ID" : "reference.frag");
    options.vert_spirv.assign(vert.begin(), vert.end());
    options.frag_spirv.assign(frag.begin(), frag.end());
    return options;
}

CpuReference cpu_reference(const PreparedScene& prepared, Shading variant, uint32_t terms, int width, int height) {
    const Scene& scene = prepared.scene;
    CpuReference out{ImageF(width, height, glm::vec4(glm::vec3(scene.background), 1.0f)),
                     std::vector<uint8_t>(size_t(width) * size_t(height), 0)};
    const glm::dmat4 inv_vp = glm::inverse(view_projection(scene, width, height));
    const std::vector<ShadeLight> lights = shade_lights(scene.lights);
    const glm::dvec3 eye = scene.camera.eye;
    std::vector<Shape> shapes;
    std::vector<glm::dmat4> inverse;
    for (size_t i = 0; i < prepared.objects.size(); ++i) {
        shapes.push_back(shape_of(scene.objects[i].mesh));
        inverse.push_back(glm::inverse(prepared.objects[i].model));
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            // The pixel centre in Vulkan's NDC (y down, as the flipped projection maps it).
            const glm::dvec4 far_h = inv_vp * glm::dvec4(2 * (x + 0.5) / width - 1, 2 * (y + 0.5) / height - 1, 1.0, 1.0);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(far_h) / far_h.w - eye);
            double best = std::numeric_limits<double>::infinity();
            glm::dvec3 best_color(0);
            for (size_t i = 0; i < shapes.size(); ++i) {
                const PreparedObject& obj = prepared.objects[i];
                const glm::dvec3 o = glm::dvec3(inverse[i] * glm::dvec4(eye, 1));
                const glm::dvec3 d = glm::normalize(glm::dvec3(inverse[i] * glm::dvec4(dir, 0)));
                const auto hit = intersect(shapes[i], o, d);
                if (!hit) continue;
                const glm::dvec3 P = glm::dvec3(obj.model * glm::dvec4(o + hit->first * d, 1));
                const double dist = glm::length(P - eye);
                if (dist >= best) continue;
                best = dist;
                const glm::dvec3 N = safe_normalize(obj.normal_matrix * hit->second);
                best_color = glm::clamp(illuminate(P, N, eye, lights, obj.material, variant == Shading::BlinnPhong, terms),
                                        glm::dvec3(0), glm::dvec3(1));
            }
            if (best == std::numeric_limits<double>::infinity()) continue;
            out.color.at(x, y) = glm::vec4(glm::vec3(best_color), 1.0f);
            out.coverage[size_t(y) * size_t(width) + size_t(x)] = 1;
        }
    return out;
}

} // namespace shadelab
