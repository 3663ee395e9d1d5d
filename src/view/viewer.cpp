#include "view/viewer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "gpu/edges.h"
#include "scene/scene_json.h"
#include "scene/scene_write.h"
#include "util/error.h"
#include "util/size.h"
#include "view/camera.h"
#include "view/detail.h"
#include "view/keys.h"
#include "view/reload.h"
#include "view/renderers.h"
#include "view/ui.h"
#include "view/window.h"

#ifndef SHADELAB_SHADER_SOURCE_DIR
#define SHADELAB_SHADER_SOURCE_DIR ""
#endif

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// Ctrl-C or SIGTERM ends the loop as closing the window does, so the screenshot is still written.
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

bool validation_from_env() {
    const char* v = std::getenv("SHADELAB_VALIDATION");
    return v && std::string(v) != "0" && std::string(v) != "";
}

// As `render` opens it, so that the same argument gives the same scene (an OBJ framed by prepare_obj).
Scene load_scene_for_view(const std::string& path, fs::path& obj_file) {
    if (!path.empty() && is_obj_path(path)) obj_file = path;
    return load_prepared(path).scene;
}

struct Reload {
    ShaderWatch watch;
    CompileBound bound = compile_bound_from_env();  // each edit compiled in a child within it
    int generation = 0;               // how many times the folder changed
    std::map<int, int> compiled;      // variant slot -> the generation it was last compiled at
    ShaderOverrides good;             // the last good compile of each variant's shaders
    double next_poll = 0;
};

// Compiles a variant from disk if the folder changed since it was last compiled (never before the
// first change: until then the embedded SPIR-V is the same code). A failure leaves the last good one.
void refresh_variant(Reload& r, ViewState& st, Shading s) {
    const int slot = variant_slot(s);
    if (r.generation == 0 || r.compiled[slot] == r.generation) return;
    r.compiled[slot] = r.generation;
    VariantSpirv v = compile_variant(r.watch.dir, s, &r.bound);
    // Also on stderr, for whoever edits the shader in a terminal next to the window.
    if (v.ok()) {
        r.good[slot] = std::move(v);
        st.shader_error.clear();
        std::fprintf(stderr, "shadelab: shaders reloaded for %s\n", to_string(s));
    } else {
        st.shader_error = v.error;
        std::fprintf(stderr, "shadelab: shader error (the last good pipeline keeps drawing):\n%s\n", v.error.c_str());
    }
}

// Writes the live scene; returns the line that says how to render it. The term view and the split are
// settings of the viewer, not of the scene, and the size is the window's.
std::string save_scene(const fs::path& path, const ViewState& st, VkExtent2D extent) {
    write_scene(path, st.scene);
    std::string line = "saved " + path.string() + ": shadelab render " + path.string() + " --size " +
                       std::to_string(extent.width) + "x" + std::to_string(extent.height);
    if (st.terms != SHADELAB_TERM_ALL || st.split) line += " (the term view and the split are not saved)";
    return line;
}

// Every vertex of the scene's objects, in world space.
std::vector<glm::dvec3> world_points(const PreparedScene& scene) {
    std::vector<glm::dvec3> out;
    for (const PreparedObject& o : scene.objects)
        for (const glm::vec3& p : o.mesh.positions) out.push_back(glm::dvec3(o.model * glm::dvec4(glm::dvec3(p), 1.0)));
    return out;
}

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Whether the mouse is on a light's marker or the split divider, which a click drags instead of probing.
bool on_a_handle(const ViewState& st, ImVec2 mouse) {
    if (st.split && std::fabs(mouse.x - st.divider * float(st.width)) < 6) return true;
    for (const Light& l : st.scene.lights) {
        glm::dvec2 px;
        if (l.type == LightType::Point && project_to_pixel(st.scene.camera, l.position, st.width, st.height, px) &&
            glm::length(px - glm::dvec2(mouse.x, mouse.y)) < 10)
            return true;
    }
    return false;
}

// Mouse and keys outside the panel: orbit (left), pan (right or middle), zoom (wheel), R, S, F12, Esc;
// a click (left, or P) pins the probe, right-click or Esc removes it.
bool handle_input(GLFWwindow* window, ViewState& st, PanelActions& a) {
    ImGuiIO& io = ImGui::GetIO();
    bool camera = false;
    const auto probe_here = [&] { pin_probe(st, int(std::floor(io.MousePos.x)), int(std::floor(io.MousePos.y))); };
    if (!io.WantCaptureMouse && st.dragged_light < 0 && !st.dragging_divider) {
        // A click is a press and release that moved under 3 pixels; a longer drag turns the camera.
        if (ImGui::IsMouseReleased(0) && io.MouseDragMaxDistanceSqr[0] < 9 && !on_a_handle(st, io.MousePos)) probe_here();
        if (ImGui::IsMouseReleased(1) && io.MouseDragMaxDistanceSqr[1] < 9) remove_probe(st);
    }
    // Every press since the last frame, even one already released (view/keys.h).
    const std::vector<int> presses = take_key_presses();
    if (!io.WantCaptureKeyboard) {
        for (const int key : presses) {
            if (key == GLFW_KEY_ESCAPE) {
                if (st.probe.pinned) remove_probe(st);
                else glfwSetWindowShouldClose(window, GLFW_TRUE);
            }
            if (key == GLFW_KEY_P && !io.WantCaptureMouse) probe_here();
            if (key == GLFW_KEY_R) a.reset_camera = true;
            if (key == GLFW_KEY_S) a.save = true;
            if (key == GLFW_KEY_F12) a.screenshot = true;
        }
    }
    if (!io.WantCaptureMouse && st.dragged_light < 0 && !st.dragging_divider) {
        const double dx = io.MouseDelta.x, dy = io.MouseDelta.y;
        if (ImGui::IsMouseDragging(0, 0.0f) && (dx != 0 || dy != 0)) {
            orbit_camera(st.scene.camera, -dx * 0.008, dy * 0.008);
            camera = true;
        } else if ((ImGui::IsMouseDragging(1, 0.0f) || ImGui::IsMouseDragging(2, 0.0f)) && (dx != 0 || dy != 0)) {
            pan_camera(st.scene.camera, dx, dy, st.height);
            camera = true;
        }
        if (io.MouseWheel != 0) {
            zoom_camera(st.scene.camera, std::pow(0.9, double(io.MouseWheel)));
            camera = true;
        }
    }
    return camera;
}

} // namespace

int run_view(const ViewArgs& a) {
    uint32_t width = 0, height = 0;
    parse_size(a.size, width, height);
    ViewState st;
    st.scene = load_scene_for_view(a.scene, st.obj_file);
    if (!a.shading.empty() && !parse_shading(a.shading, st.scene.shading))
        throw InputError("--shading " + a.shading + ": unknown shading (flat, gouraud, phong, blinn-phong)");
    st.home = st.scene.camera;

    Reload reload;
    st.shader_dir = a.shaders.empty() ? fs::path(SHADELAB_SHADER_SOURCE_DIR) : fs::path(a.shaders);
    std::error_code ec;
    if (!st.shader_dir.empty() && !fs::is_directory(st.shader_dir, ec)) {
        if (!a.shaders.empty()) throw InputError("--shaders " + a.shaders + ": not a folder");
        st.shader_dir.clear();  // an installed binary without its source tree: nothing to watch
    }
    // A folder without the lighting model would be watched for edits that can never compile.
    if (!a.shaders.empty() && !fs::is_regular_file(st.shader_dir / "lighting.glsl", ec))
        throw InputError("--shaders " + a.shaders + ": no lighting.glsl there (give a copy of the source tree's shaders/)");
    if (!st.shader_dir.empty()) reload.watch = watch_shaders(st.shader_dir);
    if (a.term == "ambient") st.terms = SHADELAB_TERM_AMBIENT;
    if (a.term == "diffuse") st.terms = SHADELAB_TERM_DIFFUSE;
    if (a.term == "specular") st.terms = SHADELAB_TERM_SPECULAR;
    if (!a.split.empty()) {
        if (!parse_shading(a.split, st.right))
            throw InputError("--split " + a.split + ": unknown shading (flat, gouraud, phong, blinn-phong)");
        st.split = true;
    }
    // The probe's pixel is the window's, checked against the size asked for.
    if (!a.probe.empty()) {
        int x = 0, y = 0;
        parse_pixel("--probe", a.probe, width, height, x, y);
        pin_probe(st, x, y);
    }
    g_stop = false;
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);

    ViewWindow win = create_view_window(width, height, a.device, validation_from_env());
    ViewRenderers views;
    int screenshots = 0;
    try {
        st.device = win.ctx.properties.deviceName;
        st.edges_supported = edges_supported(win.ctx);
        st.edges = a.edges && st.edges_supported;
        st.heat = a.heat;
        VkExtent2D extent = win.composite.extent;
        // The same prepare_scene of the same scene as render's, so --hide-ui draws render's picture.
        ensure_chains(st);
        views = build_view_renderers(win.ctx, st, extent, reload.good);
        // With the panel open at start, the model is framed in the part of the window it leaves free,
        // once: hiding or showing the panel later moves no camera, and --hide-ui keeps render's picture.
        if (!a.hide_ui && extent.width >= kPanelOpenWidth) {
            frame_right_of(st.scene.camera, world_points(views.left.scene), extent.width, extent.height, kPanelMargin + kPanelWidth);
            st.home = st.scene.camera;
            sync_view_uniforms(views, st);
        }
        st.triangles = triangle_count(views.left);
        st.details = detail_choices(views.left);
        if (!reload.watch.dir.empty()) std::fprintf(stderr, "shadelab: watching %s for shader changes\n", reload.watch.dir.string().c_str());

        bool resize = false;
        int frame = 0;          // frames presented
        bool have_shot = false;  // the screenshot buffer holds a presented frame (a resize empties it)
        for (;;) {
            // Closing, Esc or a signal ends the loop, but --screenshot first needs a presented frame
            // since the last resize.
            const bool stopping = glfwWindowShouldClose(win.window) || g_stop;
            if (stopping && (a.screenshot.empty() || have_shot)) break;
            glfwPollEvents();
            const VkExtent2D fb = framebuffer_extent(win);
            // Minimised (X11 keeps the size of an iconified window, other systems report 0 x 0):
            // nothing to draw until it comes back.
            if (fb.width == 0 || fb.height == 0 || glfwGetWindowAttrib(win.window, GLFW_ICONIFIED)) {
                if (stopping) break;
                glfwWaitEventsTimeout(0.1);
                continue;
            }
            bool resized = false;
            if (resize || fb.width != win.swapchain.extent.width || fb.height != win.swapchain.extent.height) {
                have_shot = false;
                resize_view_window(win);
                extent = win.composite.extent;
                resize_view_renderers(win.ctx, views, extent);
                resize = false;
                resized = true;
            }
            st.width = extent.width;
            st.height = extent.height;

            ImGui_ImplVulkan_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            PanelActions act;
            bool moved = false;
            if (!a.hide_ui) {
                act = draw_panel(st);
                moved = draw_view_overlays(st);
            }
            moved |= handle_input(win.window, st, act);
            if (!a.hide_ui) draw_probe_arrows(st);
            ImGui::Render();
            // A probe pinned or removed: the renderers draw with the PROBE shaders only while one is.
            if ((st.probe.pinned && !st.heat) != views.left.options.probe) act.rebuild = true;

            if (act.reset_camera) {
                st.scene.camera = st.home;
                moved = true;
            }
            // "detail": "auto" chooses again as the camera moves; a new level is a new mesh.
            if ((moved || resized) && auto_detail_changed(st, st.details, int(extent.height))) act.rebuild = true;
            if (!reload.watch.dir.empty() && seconds() >= reload.next_poll) {
                reload.next_poll = seconds() + 0.25;
                if (shaders_changed(reload.watch)) {
                    ++reload.generation;
                    act.rebuild = true;
                }
            }
            if (act.rebuild) {
                refresh_variant(reload, st, st.scene.shading);
                if (st.split) refresh_variant(reload, st, st.right);
                // Built before the old ones go: a failure keeps the last good picture.
                try {
                    ensure_chains(st);
                    ViewRenderers fresh = build_view_renderers(win.ctx, st, extent, reload.good);
                    destroy_view_renderers(win.ctx, views);
                    views = fresh;
                    st.triangles = triangle_count(views.left);
                    st.details = detail_choices(views.left);
                } catch (const std::exception& e) {
                    st.status = e.what();
                }
                moved = false;  // the new renderers already have the live scene
            }
            if (act.uniforms || moved) sync_view_uniforms(views, st);
            if (act.save) {
                try {
                    st.status = save_scene(a.save, st, extent);
                } catch (const std::exception& e) {
                    st.status = e.what();
                }
            }
            prepare_probe(st, views);

            ViewFrame f;
            f.left = &views.left;
            if (views.reference.ctx) {
                f.reference = &views.reference;
                f.heat = &views.heat;
                f.heat_range = st.heat_range;
            }
            f.right = st.split && views.right.ctx && !f.heat ? &views.right : nullptr;
            f.divider = st.divider;
            f.edges_left = views.edges_left;
            f.edges_right = f.right ? views.edges_right : VK_NULL_HANDLE;
            f.ui = a.hide_ui ? nullptr : ImGui::GetDrawData();
            // With --screenshot every frame keeps its copy, and the last one presented is written at the
            // end, however the loop ends (--frames, Esc, the window closed, SIGTERM).
            f.screenshot = !a.screenshot.empty() || act.screenshot;
            const FrameStats stats = draw_view_frame(win, f);
            resize = stats.out_of_date;
            if (!stats.presented) continue;
            read_probes(st, views);
            st.cpu_ms = stats.cpu_ms;
            st.gpu_ms = stats.gpu_ms;
            // Drawn in the next frame's panel: a frame late, and no wait of its own.
            if (f.heat) st.heat_largest = stats.heat_largest;
            have_shot = f.screenshot;
            if (act.screenshot) {
                const std::string path = "shadelab-view-" + std::to_string(++screenshots) + ".png";
                try {
                    write_png(path, screenshot_image(win), Encoding::Linear);
                    st.status = "wrote " + path;
                } catch (const std::exception& e) {
                    st.status = e.what();
                }
            }
            ++frame;
            if (a.frames > 0 && frame >= a.frames) break;
        }
        if (a.save_at_exit) std::fprintf(stderr, "shadelab: %s\n", save_scene(a.save, st, extent).c_str());
        if (!a.screenshot.empty()) {
            if (!have_shot) throw EnvironmentError("no frame was presented, so there is no screenshot");
            write_png(a.screenshot, screenshot_image(win), Encoding::Linear);
        }
    } catch (...) {
        destroy_view_renderers(win.ctx, views);
        destroy_view_window(win);
        throw;
    }
    destroy_view_renderers(win.ctx, views);
    destroy_view_window(win);
    if (int n = validation_message_count(); n > 0) {
        std::fprintf(stderr, "shadelab: %d validation messages\n", n);
        return 3;
    }
    return 0;
}

} // namespace shadelab
