#include "shading/probe_report.h"

#include "shading/oracle.h"

namespace shadelab {
namespace {

nlohmann::json vec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Phong's R = 2(N.L)N - L and Blinn-Phong's H = normalize(L + V), from unit N, L and V.
glm::dvec3 reflect_of(const glm::dvec3& N, const glm::dvec3& L) { return 2.0 * glm::dot(N, L) * N - L; }
glm::dvec3 half_of(const glm::dvec3& L, const glm::dvec3& V) { return safe_normalize(L + V); }

nlohmann::json light_json(const glm::dvec3& L, const glm::dvec3& N, const glm::dvec3& V, double NdotL, double base, double power,
                          const glm::dvec3& a, const glm::dvec3& d, const glm::dvec3& s, bool blinn) {
    nlohmann::json j{{"L", vec(L)}, {"NdotL", NdotL}};
    if (blinn) {
        j["H"] = vec(half_of(L, V));
        j["NdotH"] = base;
    } else {
        j["R"] = vec(reflect_of(N, L));
        j["VdotR"] = base;
    }
    j["power"] = power;
    j["ambient"] = vec(a);
    j["diffuse"] = vec(d);
    j["specular"] = vec(s);
    return j;
}

nlohmann::json evaluation_json(const Evaluation& e, bool blinn) {
    nlohmann::json lights = nlohmann::json::array();
    for (const TermsOfLight& t : e.lights)
        lights.push_back(light_json(t.L, e.N, e.V, t.NdotL, blinn ? t.NdotH : t.VdotR, t.power, t.ambient, t.diffuse, t.specular, blinn));
    return {{"position", vec(e.P)}, {"normal", vec(e.N)}, {"view", vec(e.V)}, {"lights", lights}, {"sum", vec(e.sum)}};
}

} // namespace

glm::dvec3 gpu_unit_normal(const GpuProbe& p) { return safe_normalize(p.normal); }
glm::dvec3 gpu_unit_view(const GpuProbe& p) { return safe_normalize(p.eye); }
glm::dvec3 gpu_unit_light(const GpuProbeLight& l) { return safe_normalize(l.l); }

std::optional<ProbeReport> probe_report(const Renderer& r) {
    std::optional<GpuProbe> gpu = read_probe(r);
    if (!gpu) return std::nullopt;
    ProbeReport out;
    out.gpu = *gpu;
    const int w = int(r.options.width), h = int(r.options.height);
    const glm::dmat4 vp = view_projection(r.scene.scene, w, h);
    out.oracle = probe_pixel(r.scene, r.options.shading, r.options.terms, vp, w, h, gpu->x, gpu->y, gpu->object, gpu->triangle);
    const PixelProbe& o = out.oracle;
    if (r.options.shading == Shading::Gouraud) {
        const glm::dvec3 P = o.bary.x * o.corners[0] + o.bary.y * o.corners[1] + o.bary.z * o.corners[2];
        glm::dvec3 N(0.0);
        for (int i = 0; i < 3; ++i) N += o.bary[i] * o.evaluations[size_t(i)].N;
        out.phong_here = evaluate(P, N, r.scene.scene.camera.eye, shade_lights(r.scene.scene.lights), r.scene.objects[gpu->object].material,
                                  false, r.options.terms);
    }
    out.difference_255 = (gpu->value - o.value) * 255.0;
    return out;
}

nlohmann::json probe_json(const ProbeReport& rep) {
    const GpuProbe& g = rep.gpu;
    const PixelProbe& o = rep.oracle;
    const bool blinn = o.shading == Shading::BlinnPhong;
    nlohmann::json gpu{{"position", vec(g.position)},
                       {"normal", vec(g.normal)},
                       {"normal_length", g.normal_length},
                       {"unit_normal", vec(gpu_unit_normal(g))},
                       {"view", vec(gpu_unit_view(g))},
                       {"depth", g.depth}};
    const glm::dvec3 N = gpu_unit_normal(g), V = gpu_unit_view(g);
    nlohmann::json lights = nlohmann::json::array();
    for (const GpuProbeLight& l : g.lights)
        lights.push_back(light_json(gpu_unit_light(l), N, V, l.NdotL, l.base, l.power, l.ambient, l.diffuse, l.specular, blinn));
    gpu["lights"] = lights;
    gpu["sum"] = vec(g.sum);
    gpu["value"] = vec(g.value);

    nlohmann::json oracle;
    if (o.shading == Shading::Gouraud) {
        nlohmann::json corners = nlohmann::json::array();
        for (int i = 0; i < 3; ++i) corners.push_back(evaluation_json(o.evaluations[size_t(i)], false));
        oracle["corners"] = corners;
        oracle["weights"] = vec(o.bary);
        if (rep.phong_here) oracle["phong_here"] = evaluation_json(*rep.phong_here, false);
        nlohmann::json colors = nlohmann::json::array();
        for (const glm::dvec3& c : g.vertex_colors) colors.push_back(vec(c));
        gpu["vertex_colors"] = colors;
        gpu["weights"] = vec(o.bary);  // the GPU interpolates with the same weights; the oracle's are given
    } else {
        oracle = evaluation_json(o.evaluations[0], blinn);
        if (o.shading == Shading::Flat) {
            oracle["centroid"] = vec(o.centroid);
            oracle["face_normal"] = vec(o.face_normal);
            gpu["centroid"] = vec(g.position);
            gpu["face_normal"] = vec(N);
        } else {
            oracle["interpolated_normal"] = vec(o.interpolated_normal);
            oracle["interpolated_normal_length"] = glm::length(o.interpolated_normal);
        }
    }
    oracle["sum"] = vec(o.sum);
    oracle["value"] = vec(o.value);
    oracle["triangle_corners"] = nlohmann::json::array({vec(o.corners[0]), vec(o.corners[1]), vec(o.corners[2])});
    return {{"pixel", {g.x, g.y}},
            {"shading", to_string(o.shading)},
            {"object", g.object},
            {"triangle", g.triangle},
            {"fragments", g.fragments},
            {"gpu", gpu},
            {"oracle", oracle},
            {"difference_255", vec(rep.difference_255)}};
}

} // namespace shadelab
