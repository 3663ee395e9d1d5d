#include "view/probe_view.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "render/gpu_probe.h"
#include "view/camera.h"
#include "view/renderers.h"
#include "view/ui.h"

namespace shadelab {
namespace {

// Each vector's colour: saturated hues that no lit surface of the example scenes takes, so that the
// screenshot test can find them (tests/view_probe.sh).
constexpr ImU32 kNormalColour = IM_COL32(255, 255, 0, 255);  // N: yellow
constexpr ImU32 kViewColour = IM_COL32(0, 200, 255, 255);    // V: cyan, a ring (it points at the eye)
constexpr ImU32 kReflectColour = IM_COL32(255, 0, 255, 255); // R: magenta
constexpr ImU32 kHalfColour = IM_COL32(0, 255, 0, 255);      // H: green
constexpr ImU32 kLightColours[] = {IM_COL32(255, 128, 0, 255), IM_COL32(255, 60, 60, 255), IM_COL32(160, 110, 255, 255),
                                   IM_COL32(255, 180, 120, 255)};  // L, by light

ImU32 light_colour(size_t i) { return kLightColours[i % (sizeof kLightColours / sizeof kLightColours[0])]; }

void arrow(ImDrawList* draw, const Camera& cam, const glm::dvec3& from, const glm::dvec3& dir, double length, double w, double h, ImU32 colour,
           const char* label) {
    glm::dvec2 a, b;
    if (!project_to_pixel(cam, from, w, h, a) || !project_to_pixel(cam, from + dir * length, w, h, b)) return;
    const ImVec2 p0(float(a.x), float(a.y)), p1(float(b.x), float(b.y));
    draw->AddLine(p0, p1, colour, 3.0f);
    const glm::dvec2 d = b - a;
    const double len = glm::length(d);
    if (len > 4) {
        const glm::dvec2 u = d / len, n(-u.y, u.x);
        const glm::dvec2 base = b - u * 9.0;
        draw->AddTriangleFilled(p1, ImVec2(float(base.x + n.x * 5), float(base.y + n.y * 5)),
                                ImVec2(float(base.x - n.x * 5), float(base.y - n.y * 5)), colour);
    }
    draw->AddText(ImVec2(p1.x + 4, p1.y - 14), colour, label);
}

// "0.123 0.456 0.789": three decimals, so that a line fits the panel's width.
std::string v3(const glm::dvec3& v) {
    char s[96];
    std::snprintf(s, sizeof s, "%.3f %.3f %.3f", v.x, v.y, v.z);
    return s;
}

void side_section(const char* title, const ProbeReport& rep) {
    const GpuProbe& g = rep.gpu;
    const PixelProbe& o = rep.oracle;
    const bool blinn = o.shading == Shading::BlinnPhong;
    ImGui::Text("%s: object %u, triangle %u", title, g.object, g.triangle);
    const glm::dvec3 gpu = g.value * 255.0, oracle = o.value * 255.0;
    ImGui::Text("GPU     %6.1f %6.1f %6.1f  /255", gpu.x, gpu.y, gpu.z);
    ImGui::Text("oracle  %6.1f %6.1f %6.1f  /255", oracle.x, oracle.y, oracle.z);
    ImGui::Text("GPU - oracle  %+.2f %+.2f %+.2f  /255", rep.difference_255.x, rep.difference_255.y, rep.difference_255.z);
    if (o.shading == Shading::Gouraud) {
        ImGui::TextWrapped("Gouraud lights the three corners and interpolates their colours:");
        for (int i = 0; i < 3; ++i) {
            const Evaluation& e = o.evaluations[size_t(i)];
            ImGui::Text("corner %d  w %.3f  c %s", i, o.bary[i], v3(g.vertex_colors[size_t(i)]).c_str());
            for (size_t l = 0; l < e.lights.size(); ++l)
                ImGui::Text("  L%zu N.L %.3f V.R %.3f ^n %.4f", l, e.lights[l].NdotL, e.lights[l].VdotR, e.lights[l].power);
        }
        ImGui::Text("clamp(sum w c) = %s", v3(glm::clamp(o.sum, 0.0, 1.0)).c_str());
        if (rep.phong_here) {
            ImGui::TextWrapped("Phong would evaluate here (the arrows), at the interpolated point and normal:");
            for (size_t l = 0; l < rep.phong_here->lights.size(); ++l) {
                const TermsOfLight& t = rep.phong_here->lights[l];
                ImGui::Text("  L%zu N.L %.3f V.R %.3f ^n %.4f", l, t.NdotL, t.VdotR, t.power);
                ImGui::Text("     specular %s", v3(t.specular).c_str());
            }
        }
        return;
    }
    if (o.shading == Shading::Flat) {
        ImGui::Text("lit at the centroid %s", v3(g.position).c_str());
        ImGui::Text("face normal %s", v3(gpu_unit_normal(g)).c_str());
    } else {
        ImGui::Text("P  %s", v3(g.position).c_str());
        ImGui::Text("N  %s  |N| %.4f", v3(g.normal).c_str(), g.normal_length);
        ImGui::TextWrapped("the shader divides by |N|; the oracle's unit N:");
        ImGui::Text("   %s", v3(o.evaluations[0].N).c_str());
    }
    ImGui::Text("V  %s", v3(gpu_unit_view(g)).c_str());
    for (size_t l = 0; l < g.lights.size(); ++l) {
        const GpuProbeLight& t = g.lights[l];
        ImGui::Text("L%zu %s", l, v3(gpu_unit_light(t)).c_str());
        ImGui::Text("   N.L %.3f  %s %.3f  ^n %.4f", t.NdotL, blinn ? "N.H" : "V.R", t.base, t.power);
        ImGui::Text("   ambient  %s", v3(t.ambient).c_str());
        ImGui::Text("   diffuse  %s", v3(t.diffuse).c_str());
        ImGui::Text("   specular %s", v3(t.specular).c_str());
    }
    ImGui::Text("sum     %s", v3(g.sum).c_str());
    ImGui::Text("clamped %s", v3(glm::clamp(g.sum, 0.0, 1.0)).c_str());
}

} // namespace

void pin_probe(ViewState& st, int x, int y) {
    st.probe.pinned = true;
    st.probe.placed = false;
    st.probe.pixel = {x, y};
    st.probe.left.reset();
    st.probe.right.reset();
}

void remove_probe(ViewState& st) { st.probe = ViewProbe{}; }

void prepare_probe(ViewState& st, ViewRenderers& views) {
    ViewProbe& p = st.probe;
    if (!p.pinned) return;
    if (p.placed) {
        glm::dvec2 px;
        const bool in_front = project_to_pixel(st.scene.camera, p.point, st.width, st.height, px);
        p.pixel = in_front ? glm::ivec2(int(std::floor(px.x)), int(std::floor(px.y))) : glm::ivec2(-1, -1);
    }
    for (Renderer* r : {&views.left, &views.right})
        if (r->ctx && r->options.probe) set_probe_pixel(*r, p.pixel.x, p.pixel.y);
}

void read_probes(ViewState& st, ViewRenderers& views) {
    ViewProbe& p = st.probe;
    if (!p.pinned) return;
    p.left = views.left.options.probe ? probe_report(views.left) : std::nullopt;
    p.right = views.right.ctx && views.right.options.probe ? probe_report(views.right) : std::nullopt;
    if (p.placed) return;
    if (!p.left) {
        if (views.left.options.probe) {
            st.status = "no object at " + std::to_string(p.pixel.x) + "," + std::to_string(p.pixel.y);
            remove_probe(st);
        }
        return;
    }
    const PixelProbe& o = p.left->oracle;
    p.point = o.bary.x * o.corners[0] + o.bary.y * o.corners[1] + o.bary.z * o.corners[2];
    p.placed = true;
}

void probe_section(ViewState& st) {
    const ViewProbe& p = st.probe;
    if (!p.pinned) {
        ImGui::TextDisabled("click (or P) on the model: probe a pixel");
        return;
    }
    if (!ImGui::CollapsingHeader("Probe", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::Text("pixel %d,%d", p.pixel.x, p.pixel.y);
    ImGui::TextDisabled("right-click or Esc removes it");
    if (!p.left && !p.right) ImGui::TextDisabled("the point is hidden or off the picture");
    if (p.left) side_section(to_string(st.scene.shading), *p.left);
    if (p.right) {
        ImGui::Separator();
        side_section(to_string(st.right), *p.right);
    }
}

void draw_probe_arrows(const ViewState& st) {
    const ViewProbe& p = st.probe;
    if (!p.placed) return;
    // The side the point shows on.
    const bool right = st.split && p.right && double(p.pixel.x) >= double(st.divider) * st.width;
    const std::optional<ProbeReport>& rep = right ? p.right : p.left;
    if (!rep) return;
    const Camera& cam = st.scene.camera;
    const double w = st.width, h = st.height;
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    // About a tenth of the picture's height at the point's distance.
    const double length = 0.2 * glm::length(cam.eye - p.point) * std::tan(glm::radians(cam.fov_y) / 2);
    const GpuProbe& g = rep->gpu;
    const PixelProbe& o = rep->oracle;
    // Where the variant evaluated the model, and with which vectors: flat at its centroid; Phong and
    // Blinn-Phong at the point, the GPU's; Gouraud evaluates only at the corners, so the arrows are
    // Phong's at the point (the panel shows the corners').
    glm::dvec3 at = p.point, N, V;
    std::vector<glm::dvec3> L;
    if (o.shading == Shading::Gouraud && rep->phong_here) {
        N = rep->phong_here->N;
        V = rep->phong_here->V;
        for (const TermsOfLight& t : rep->phong_here->lights) L.push_back(t.L);
    } else {
        if (o.shading == Shading::Flat) at = g.position;
        N = gpu_unit_normal(g);
        V = gpu_unit_view(g);
        for (const GpuProbeLight& l : g.lights) L.push_back(gpu_unit_light(l));
    }
    glm::dvec2 c;
    if (!project_to_pixel(cam, at, w, h, c)) return;
    const ImVec2 centre(float(c.x), float(c.y));
    for (size_t i = 0; i < L.size(); ++i) {
        const std::string label = "L" + std::to_string(i);
        arrow(draw, cam, at, L[i], length, w, h, light_colour(i), label.c_str());
    }
    if (o.shading == Shading::BlinnPhong) {
        for (const glm::dvec3& l : L) arrow(draw, cam, at, safe_normalize(l + V), length, w, h, kHalfColour, "H");
    } else {
        for (const glm::dvec3& l : L) arrow(draw, cam, at, 2.0 * glm::dot(N, l) * N - l, length, w, h, kReflectColour, "R");
    }
    arrow(draw, cam, at, N, length, w, h, kNormalColour, "N");
    // V points at the eye, so on the picture it is a point: a ring around it.
    draw->AddCircle(centre, 9.0f, kViewColour, 0, 3.0f);
    draw->AddText(ImVec2(centre.x - 22, centre.y + 6), kViewColour, "V");
    if (o.shading == Shading::Flat) {
        glm::dvec2 q;
        if (project_to_pixel(cam, p.point, w, h, q)) draw->AddCircleFilled(ImVec2(float(q.x), float(q.y)), 3.0f, kNormalColour);
    }
}

} // namespace shadelab
