#include "view/ui.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "view/camera.h"
#include "view/heatmap.h"

namespace shadelab {
namespace {

// ImGui edits floats; the scene keeps doubles. Only a value the user touched is written back, so an
// untouched scene stays bit-exact (a saved file then renders exactly the same picture).
bool edit_colour(const char* label, glm::dvec3& c) {
    float f[3] = {float(c.x), float(c.y), float(c.z)};
    if (!ImGui::ColorEdit3(label, f, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR)) return false;
    c = glm::dvec3(std::max(f[0], 0.0f), std::max(f[1], 0.0f), std::max(f[2], 0.0f));
    return true;
}

bool edit_vec(const char* label, glm::dvec3& v, float speed, bool nonzero) {
    float f[3] = {float(v.x), float(v.y), float(v.z)};
    if (!ImGui::DragFloat3(label, f, speed, -1e5f, 1e5f, "%.3f")) return false;
    const glm::dvec3 n(f[0], f[1], f[2]);
    if (nonzero && n == glm::dvec3(0)) return false;  // a directional light needs a direction
    v = n;
    return true;
}

bool shading_combo(const char* label, Shading& s) {
    static const char* names[] = {"flat", "Gouraud", "Phong", "Blinn-Phong"};
    int i = int(s);
    if (!ImGui::Combo(label, &i, names, 4)) return false;
    s = Shading(i);
    return true;
}

void lights_section(ViewState& st, PanelActions& a) {
    if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
    std::vector<Light>& lights = st.scene.lights;
    int remove = -1;
    for (size_t i = 0; i < lights.size(); ++i) {
        Light& l = lights[i];
        ImGui::PushID(int(i));
        char title[32];
        std::snprintf(title, sizeof title, "Light %zu", i);
        if (ImGui::TreeNodeEx(title, ImGuiTreeNodeFlags_DefaultOpen)) {
            int type = int(l.type);
            static const char* types[] = {"point", "directional"};
            if (ImGui::Combo("type", &type, types, 2)) {
                l.type = LightType(type);
                a.uniforms = true;
            }
            if (l.type == LightType::Point) a.uniforms |= edit_vec("position", l.position, 0.02f, false);
            else a.uniforms |= edit_vec("direction", l.direction, 0.01f, true);
            a.uniforms |= edit_colour("ambient", l.ambient);
            a.uniforms |= edit_colour("diffuse", l.diffuse);
            a.uniforms |= edit_colour("specular", l.specular);
            if (ImGui::SmallButton("remove")) remove = int(i);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (remove >= 0) {
        lights.erase(lights.begin() + remove);
        a.rebuild = true;  // the light count is a specialisation constant
    }
    if (int(lights.size()) < kMaxLights && ImGui::Button("add light")) {
        lights.push_back(Light{});
        a.rebuild = true;
    }
}

// A mesh file's level of detail: "auto" with its bound in pixels, or a level of its chain; and what is
// drawn, its triangles and its error in pixels.
void detail_controls(ViewState& st, MeshSpec& m, PanelActions& a) {
    const auto found = st.chains.find(m.file);
    if (found == st.chains.end() || !found->second) return;
    const LodChain& chain = *found->second;
    a.rebuild |= ImGui::Checkbox("auto detail", &m.auto_detail);
    if (m.auto_detail) {
        float px = float(m.max_error_px);
        if (ImGui::SliderFloat("max error", &px, 0.05f, 8.0f, "%.2f px", ImGuiSliderFlags_Logarithmic)) {
            m.max_error_px = std::max(double(px), 0.01);
            a.rebuild = true;
        }
    } else {
        int level = 0;
        for (size_t i = 0; i < chain.levels.size(); ++i)
            if (chain.levels[i].share == m.detail) level = int(i);
        const std::string label = "detail " + share_text(chain.levels[size_t(level)].share);
        if (ImGui::SliderInt("level", &level, 0, int(chain.levels.size()) - 1, label.c_str())) {
            m.detail = chain.levels[size_t(level)].share;
            a.rebuild = true;
        }
    }
    if (size_t(st.object) < st.details.size()) {
        const DetailChoice& d = st.details[size_t(st.object)];
        ImGui::Text("detail %s: %zu of %zu triangles", share_text(d.share).c_str(), d.triangles, d.authored_triangles);
        ImGui::Text("geometric error %.3f px", d.error_px);
    }
    if (!chain.stall.empty()) ImGui::TextWrapped("levels end: %s", chain.stall.c_str());
}

void object_section(ViewState& st, PanelActions& a) {
    if (!ImGui::CollapsingHeader("Object", ImGuiTreeNodeFlags_DefaultOpen) || st.scene.objects.empty()) return;
    if (st.scene.objects.size() > 1)
        ImGui::SliderInt("object", &st.object, 0, int(st.scene.objects.size()) - 1);
    st.object = std::clamp(st.object, 0, int(st.scene.objects.size()) - 1);
    Object& o = st.scene.objects[size_t(st.object)];
    MeshSpec& m = o.mesh;

    static const char* prims[] = {"sphere", "icosphere", "torus", "cube", "plane", "OBJ file"};
    const bool has_file = !st.obj_file.empty() || m.primitive == Primitive::File;
    int p = int(m.primitive);
    if (ImGui::Combo("mesh", &p, prims, has_file ? 6 : 5)) {
        const Primitive before = m.primitive;
        m.primitive = Primitive(p);
        if (m.primitive == Primitive::File && m.file.empty()) m.file = st.obj_file;
        // Each primitive's own defaults, as a scene file would give them.
        if (m.primitive != before) {
            if (m.primitive == Primitive::Icosphere) m.subdivisions = 3;
            if (m.primitive == Primitive::Plane) m.subdivisions = 8;
            if (m.primitive == Primitive::Torus) m.segments = 48, m.rings = 24;
            if (m.primitive == Primitive::Sphere) m.segments = 64, m.rings = 32;
        }
        a.rebuild = true;
    }
    // Tessellation: the scene format allows more, the slider stops where a CPU device stays interactive.
    switch (m.primitive) {
    case Primitive::Sphere:
        a.rebuild |= ImGui::SliderInt("segments", &m.segments, 3, 512);
        a.rebuild |= ImGui::SliderInt("rings", &m.rings, 2, 256);
        break;
    case Primitive::Torus:
        a.rebuild |= ImGui::SliderInt("segments", &m.segments, 3, 512);
        a.rebuild |= ImGui::SliderInt("rings", &m.rings, 3, 256);
        break;
    case Primitive::Icosphere: a.rebuild |= ImGui::SliderInt("subdivisions", &m.subdivisions, 0, 6); break;
    case Primitive::Plane: a.rebuild |= ImGui::SliderInt("subdivisions", &m.subdivisions, 1, 256); break;
    case Primitive::Cube: break;
    case Primitive::File:
        ImGui::TextWrapped("%s", m.file.filename().string().c_str());
        detail_controls(st, m, a);
        break;
    }
    static const char* modes[] = {"mesh", "angle", "area", "uniform"};
    int n = int(o.normals);
    if (ImGui::Combo("normals", &n, modes, 4)) {
        o.normals = NormalMode(n);
        a.rebuild = true;
    }
    float crease = float(o.crease_angle);
    if (ImGui::SliderFloat("crease angle", &crease, 0.0f, 180.0f, "%.1f deg")) {
        o.crease_angle = std::clamp(double(crease), 0.0, 180.0);
        a.rebuild = true;
    }

    ImGui::Separator();
    ImGui::Text("material");
    a.uniforms |= edit_colour("ambient##m", o.material.ambient);
    a.uniforms |= edit_colour("diffuse##m", o.material.diffuse);
    a.uniforms |= edit_colour("specular##m", o.material.specular);
    float n_shine = float(o.material.shininess);
    if (ImGui::SliderFloat("shininess", &n_shine, 1.0f, 2048.0f, "%.1f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoRoundToFormat)) {
        o.material.shininess = std::clamp(double(n_shine), 1.0, 2048.0);
        a.uniforms = true;
    }
}

} // namespace

PanelActions draw_panel(ViewState& st) {
    PanelActions a;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, std::max(float(st.height) - 16, 120.0f)), ImGuiCond_FirstUseEver);
    // In a small window the panel would hide the picture: it starts folded (click its title to open).
    ImGui::SetNextWindowCollapsed(st.width < 600, ImGuiCond_FirstUseEver);
    ImGui::Begin("shadelab");

    ImGui::Text("%s", st.device.c_str());
    ImGui::Text("%ux%u  %zu triangles", st.width, st.height, st.triangles);
    ImGui::Text("frame: CPU %.2f ms, GPU %.2f ms", st.cpu_ms, st.gpu_ms);

    if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) {
        a.rebuild |= shading_combo("variant", st.scene.shading);
        int term = st.terms == SHADELAB_TERM_ALL ? 0 : st.terms == SHADELAB_TERM_AMBIENT ? 1 : st.terms == SHADELAB_TERM_DIFFUSE ? 2 : 3;
        const int before = term;
        ImGui::RadioButton("full", &term, 0);
        ImGui::SameLine();
        ImGui::RadioButton("ambient", &term, 1);
        ImGui::SameLine();
        ImGui::RadioButton("diffuse", &term, 2);
        ImGui::SameLine();
        ImGui::RadioButton("specular", &term, 3);
        if (term != before) {
            static const uint32_t bits[] = {SHADELAB_TERM_ALL, SHADELAB_TERM_AMBIENT, SHADELAB_TERM_DIFFUSE, SHADELAB_TERM_SPECULAR};
            st.terms = bits[term];
            a.rebuild = true;
        }
        if (st.edges_supported) {
            if (ImGui::Checkbox("show edges", &st.edges)) a.rebuild = true;
        } else {
            ImGui::TextDisabled("show edges: the device lacks fillModeNonSolid");
        }
        ImGui::SameLine();
        if (ImGui::Checkbox("split view", &st.split)) a.rebuild = true;
        if (st.split) {
            a.rebuild |= shading_combo("right side", st.right);
            ImGui::SliderFloat("divider", &st.divider, 0.0f, 1.0f);
        }
        if (ImGui::Checkbox("heat map: |variant - Phong, fine|", &st.heat)) a.rebuild = true;
        if (st.heat) {
            a.uniforms |= ImGui::SliderFloat("bar top", &st.heat_range, 0.001f, 1.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
            ImGui::Text("largest difference %.4f (%.1f/255)", st.heat_largest, st.heat_largest * 255.0f);
        }
        a.uniforms |= edit_colour("background", st.scene.background);
    }
    lights_section(st, a);
    object_section(st, a);

    if (ImGui::CollapsingHeader("Files", ImGuiTreeNodeFlags_DefaultOpen)) {
        a.screenshot = ImGui::Button("screenshot (F12)");
        ImGui::SameLine();
        a.save = ImGui::Button("save scene (S)");
        ImGui::SameLine();
        a.reset_camera = ImGui::Button("camera (R)");
        if (!st.status.empty()) ImGui::TextWrapped("%s", st.status.c_str());
        if (!st.shader_dir.empty()) ImGui::TextWrapped("hot reload: %s", st.shader_dir.string().c_str());
        if (!st.shader_error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", st.shader_error.c_str());
    }
    ImGui::End();
    return a;
}

bool draw_view_overlays(ViewState& st) {
    ImGuiIO& io = ImGui::GetIO();
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const double w = st.width, h = st.height;
    bool moved = false;

    if (st.heat) {
        // The colour bar, top = heat_range, along the right edge.
        const float x1 = float(w) - 12, x0 = x1 - 16, y0 = 40, y1 = std::max(float(h) - 40, y0 + 20);
        const int steps = 32;
        for (int i = 0; i < steps; ++i) {
            const float t0 = float(i) / steps, t1 = float(i + 1) / steps;
            auto col = [](float t) {
                const glm::vec3 c = heat_colour(t);
                return IM_COL32(int(c.r * 255), int(c.g * 255), int(c.b * 255), 255);
            };
            const float ya = y1 - (y1 - y0) * t1, yb = y1 - (y1 - y0) * t0;
            draw->AddRectFilledMultiColor(ImVec2(x0, ya), ImVec2(x1, yb), col(t1), col(t1), col(t0), col(t0));
        }
        draw->AddRect(ImVec2(x0, y0), ImVec2(x1, y1), IM_COL32(255, 255, 255, 200));
        char label[32];
        std::snprintf(label, sizeof label, "%.3f", st.heat_range);
        draw->AddText(ImVec2(x0 - 44, y0 - 6), IM_COL32(255, 255, 255, 255), label);
        draw->AddText(ImVec2(x0 - 12, y1 - 6), IM_COL32(255, 255, 255, 255), "0");
    }
    if (st.split && !st.heat) {
        const float x = st.divider * float(w);
        draw->AddLine(ImVec2(x, 0), ImVec2(x, float(h)), IM_COL32(255, 255, 255, 160), 2.0f);
        if (!io.WantCaptureMouse && ImGui::IsMouseClicked(0) && std::fabs(io.MousePos.x - x) < 6) st.dragging_divider = true;
        if (st.dragging_divider) st.divider = std::clamp(io.MousePos.x / float(w), 0.0f, 1.0f);
        if (!ImGui::IsMouseDown(0)) st.dragging_divider = false;
    }

    for (size_t i = 0; i < st.scene.lights.size(); ++i) {
        Light& l = st.scene.lights[i];
        if (l.type != LightType::Point) continue;
        glm::dvec2 px;
        if (!project_to_pixel(st.scene.camera, l.position, w, h, px)) continue;
        const ImVec2 c(float(px.x), float(px.y));
        const bool hot = int(i) == st.dragged_light;
        draw->AddCircleFilled(c, 6.0f, hot ? IM_COL32(255, 220, 0, 255) : IM_COL32(255, 255, 160, 220));
        draw->AddCircle(c, 6.0f, IM_COL32(0, 0, 0, 255), 0, 1.5f);
        const float dx = io.MousePos.x - c.x, dy = io.MousePos.y - c.y;
        if (!io.WantCaptureMouse && st.dragged_light < 0 && !st.dragging_divider && ImGui::IsMouseClicked(0) &&
            dx * dx + dy * dy < 100.0f)
            st.dragged_light = int(i);
    }
    if (st.dragged_light >= 0 && size_t(st.dragged_light) < st.scene.lights.size()) {
        Light& l = st.scene.lights[size_t(st.dragged_light)];
        if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
            l.position = drag_in_view_plane(st.scene.camera, l.position, io.MouseDelta.x, io.MouseDelta.y, h);
            moved = true;
        }
    }
    if (!ImGui::IsMouseDown(0)) st.dragged_light = -1;
    return moved;
}

} // namespace shadelab
