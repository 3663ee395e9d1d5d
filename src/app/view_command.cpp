#include "app/view_command.h"

#include <atomic>
#include <chrono>
#include <cstring>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "app/render_command.h"
#include "app/view_camera.h"
#include "app/view_heatmap.h"
#include "app/view_reload.h"
#include "app/view_ui.h"
#include "app/view_window.h"
#include "gpu/edges.h"
#include "scene/scene_json.h"
#include "scene/scene_write.h"
#include "util/error.h"

#ifndef SHADELAB_SHADER_SOURCE_DIR
#define SHADELAB_SHADER_SOURCE_DIR ""
#endif

namespace shadelab {

void add_view_command(CLI::App& app, ViewArgs& a) {
    CLI::App* cmd = app.add_subcommand("view", "Explore a scene live in a window (GLFW + Dear ImGui)");
    cmd->add_option("scene", a.scene, "Scene file (.json) or mesh (.obj); default: the built-in sphere scene");
    cmd->add_option("--shading", a.shading, "flat | gouraud | phong | blinn-phong (default: the scene's)");
    cmd->add_option("--size", a.size, "Window size WxH")->capture_default_str();
    cmd->add_option("--frames", a.frames, "Draw N frames, then exit (for scripted runs)")->check(CLI::Range(1, 100000));
    cmd->add_option("--screenshot", a.screenshot, "PNG of the last presented frame, written when the viewer ends (F12 writes numbered ones)");
    cmd->add_flag("--hide-ui", a.hide_ui, "No panel or markers: the picture is exactly what `render` draws");
    cmd->add_option("--device", a.device, "Vulkan device: an index or part of its name");
    cmd->add_option("--shaders", a.shaders, "Folder of GLSL sources to hot-reload (default: the source tree's shaders/)");
    cmd->add_option("--save", a.save, "Scene file that S writes")->capture_default_str();
    cmd->add_flag("--save-at-exit", a.save_at_exit, "Also write the scene file when the viewer ends");
    cmd->add_option("--term", a.term, "Start with one term: full | ambient | diffuse | specular")
        ->check(CLI::IsMember({"full", "ambient", "diffuse", "specular"}))
        ->capture_default_str();
    cmd->add_flag("--edges", a.edges, "Start with the edges overlay on");
    cmd->add_flag("--heat", a.heat, "Start with the difference heat map against Phong at high tessellation");
    cmd->add_option("--split", a.split, "Start in split view with this variant right of the divider");
}

namespace {

namespace fs = std::filesystem;

// Ctrl-C or SIGTERM ends the loop as closing the window does, so the screenshot is still written.
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }

bool validation_from_env() {
    const char* v = std::getenv("SHADELAB_VALIDATION");
    return v && std::string(v) != "0" && std::string(v) != "";
}

// As `render` opens it, so that the same argument gives the same scene.
PreparedScene load_prepared(const std::string& path, fs::path& obj_file) {
    if (path.empty()) return prepare_scene(default_scene());
    fs::path p(path);
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj") {
        obj_file = p;
        return prepare_obj(p);
    }
    return prepare_scene(load_scene(p));
}

// Index of a variant's shader files in the hot-reload cache: Blinn-Phong shares Phong's.
int variant_slot(Shading s) { return s == Shading::Flat ? 0 : s == Shading::Gouraud ? 1 : 2; }

struct Reload {
    ShaderWatch watch;
    bool active = false;                // a file changed since the start: compile from disk from now on
    std::map<int, VariantSpirv> good;   // the last good compile of each variant's shaders
    double next_poll = 0;
};

// Compiles a variant from disk (once hot reload is active); a failure leaves the last good one in place.
void refresh_variant(Reload& r, ViewState& st, Shading s) {
    if (!r.active) return;
    VariantSpirv v = compile_variant(r.watch.dir, s);
    // Also on stderr, for whoever edits the shader in a terminal next to the window.
    if (v.ok()) {
        r.good[variant_slot(s)] = std::move(v);
        st.shader_error.clear();
        std::fprintf(stderr, "shadelab: shaders reloaded for %s\n", to_string(s));
    } else {
        st.shader_error = v.error;
        std::fprintf(stderr, "shadelab: shader error (the last good pipeline keeps drawing):\n%s\n", v.error.c_str());
    }
}

Renderer build_renderer(Context& ctx, const ViewState& st, Shading shading, VkExtent2D extent, const Reload& reload) {
    RenderOptions o;
    o.width = extent.width;
    o.height = extent.height;
    o.shading = shading;
    o.terms = st.terms;
    if (auto it = reload.good.find(variant_slot(shading)); it != reload.good.end()) {
        o.vert_spirv = it->second.vert;
        o.frag_spirv = it->second.frag;
    }
    return create_renderer(ctx, prepare_scene(st.scene), o);
}

// The target follows the window, and so does the colour readback buffer (the heat map reads it).
void resize_renderer(Renderer& r, VkExtent2D e) {
    vkDeviceWaitIdle(r.ctx->device);
    destroy_target(*r.ctx, r.target);
    r.target = create_target(*r.ctx, e, false);
    destroy_buffer(*r.ctx, r.color_readback);
    r.color_readback = create_buffer(*r.ctx, VkDeviceSize(e.width) * e.height * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    r.options.width = e.width;
    r.options.height = e.height;
    update_uniforms(r);
}

// The live scene's camera, lights, background and materials into a renderer built from it.
void sync_uniforms(Renderer& r, const ViewState& st) {
    r.scene.scene.camera = st.scene.camera;
    r.scene.scene.lights = st.scene.lights;
    r.scene.scene.background = st.scene.background;
    for (size_t i = 0; i < r.scene.objects.size() && i < st.scene.objects.size(); ++i)
        r.scene.objects[i].material = st.scene.objects[i].material;
    update_uniforms(r);
}

// The edges overlay's pipeline for a renderer's vertex layout, or none when it is off.
struct Edges {
    VkPipeline left = VK_NULL_HANDLE, right = VK_NULL_HANDLE;
};
void destroy_edges(const Context& ctx, Edges& e) {
    if (e.left) vkDestroyPipeline(ctx.device, e.left, nullptr);
    if (e.right) vkDestroyPipeline(ctx.device, e.right, nullptr);
    e = Edges{};
}
Edges build_edges(const Context& ctx, const ViewState& st, const Renderer& left, const Renderer& right) {
    Edges e;
    if (!st.edges || !st.edges_supported) return e;
    e.left = create_edges_pipeline(ctx, left.layout, left.options.shading == Shading::Flat);
    try {
        if (right.ctx) e.right = create_edges_pipeline(ctx, right.layout, right.options.shading == Shading::Flat);
    } catch (...) {
        destroy_edges(ctx, e);
        throw;
    }
    return e;
}

// The heat map: the reference renderer (Phong, fine; view_heatmap.h) and the picture's pixels.
struct Heat {
    Renderer reference;
    Buffer pixels;        // RGBA8, the composite's size
    bool stale = true;    // the scene, the view or the size changed since it was computed
};
void destroy_heat(const Context& ctx, Heat& h) {
    destroy_renderer(h.reference);
    destroy_buffer(ctx, h.pixels);
    h = Heat{};
}
Heat build_heat(Context& ctx, const ViewState& st, VkExtent2D extent) {
    Heat h;
    if (!st.heat) return h;
    RenderOptions o;
    o.width = extent.width;
    o.height = extent.height;
    o.shading = Shading::Phong;
    o.terms = st.terms;  // like with like: the term view applies to both
    h.reference = create_renderer(ctx, prepare_scene(heat_reference_scene(st.scene)), o);
    try {
        h.pixels = create_buffer(ctx, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    } catch (...) {
        destroy_renderer(h.reference);
        throw;
    }
    return h;
}
// Both pictures through the headless path (render_frames, read_back), then the map on the CPU.
void update_heat(Heat& h, Renderer& left, ViewState& st) {
    render_frames(left, 1);
    render_frames(h.reference, 1);
    const ImageF a = read_back(left).color;
    const ImageF b = read_back(h.reference).color;
    const std::vector<uint8_t> bytes = encode_rgba8(difference_heatmap(a, b, st.heat_range, st.heat_largest), Encoding::Linear);
    std::memcpy(h.pixels.mapped, bytes.data(), std::min(bytes.size(), size_t(h.pixels.size)));
    h.stale = false;
}

size_t triangle_count(const Renderer& r) {
    size_t n = 0;
    for (const PreparedObject& o : r.scene.objects) n += o.mesh.triangle_count();
    return n;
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

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Mouse and keys outside the panel: orbit (left), pan (right or middle), zoom (wheel), R, S, F12, Esc.
bool handle_input(GLFWwindow* window, ViewState& st, PanelActions& a) {
    ImGuiIO& io = ImGui::GetIO();
    bool camera = false;
    if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
        if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) a.reset_camera = true;
        if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) a.save = true;
        if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) a.screenshot = true;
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
    PreparedScene prepared = load_prepared(a.scene, st.obj_file);
    if (!a.shading.empty() && !parse_shading(a.shading, prepared.scene.shading))
        throw InputError("--shading " + a.shading + ": unknown shading (flat, gouraud, phong, blinn-phong)");
    st.scene = prepared.scene;
    st.home = st.scene.camera;

    Reload reload;
    st.shader_dir = a.shaders.empty() ? fs::path(SHADELAB_SHADER_SOURCE_DIR) : fs::path(a.shaders);
    std::error_code ec;
    if (!st.shader_dir.empty() && !fs::is_directory(st.shader_dir, ec)) {
        if (!a.shaders.empty()) throw InputError("--shaders " + a.shaders + ": not a folder");
        st.shader_dir.clear();  // an installed binary without its source tree: nothing to watch
    }
    if (!st.shader_dir.empty()) reload.watch = watch_shaders(st.shader_dir);
    if (a.term == "ambient") st.terms = SHADELAB_TERM_AMBIENT;
    if (a.term == "diffuse") st.terms = SHADELAB_TERM_DIFFUSE;
    if (a.term == "specular") st.terms = SHADELAB_TERM_SPECULAR;
    if (!a.split.empty()) {
        if (!parse_shading(a.split, st.right))
            throw InputError("--split " + a.split + ": unknown shading (flat, gouraud, phong, blinn-phong)");
        st.split = true;
    }
    g_stop = false;
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);

    ViewWindow win = create_view_window(width, height, a.device, validation_from_env());
    Renderer left, right;
    Edges edges;
    Heat heat;
    int screenshots = 0;
    try {
        st.device = win.ctx.properties.deviceName;
        st.edges_supported = edges_supported(win.ctx);
        st.edges = a.edges && st.edges_supported;
        st.heat = a.heat;
        VkExtent2D extent = win.composite.extent;
        RenderOptions options;
        options.width = extent.width;
        options.height = extent.height;
        options.shading = st.scene.shading;
        options.terms = st.terms;
        left = create_renderer(win.ctx, std::move(prepared), options);
        if (st.split) right = build_renderer(win.ctx, st, st.right, extent, reload);
        edges = build_edges(win.ctx, st, left, right);
        heat = build_heat(win.ctx, st, extent);
        st.triangles = triangle_count(left);
        if (!reload.watch.dir.empty()) std::fprintf(stderr, "shadelab: watching %s for shader changes\n", reload.watch.dir.string().c_str());

        bool resize = false;
        int frame = 0;  // frames presented
        while (!glfwWindowShouldClose(win.window) && !g_stop) {
            glfwPollEvents();
            const VkExtent2D fb = framebuffer_extent(win);
            if (fb.width == 0 || fb.height == 0) {  // minimised: nothing to draw until it comes back
                glfwWaitEventsTimeout(0.1);
                continue;
            }
            if (resize || fb.width != win.swapchain.extent.width || fb.height != win.swapchain.extent.height) {
                resize_view_window(win);
                extent = win.composite.extent;
                resize_renderer(left, extent);
                if (right.ctx) resize_renderer(right, extent);
                if (heat.reference.ctx) {
                    resize_renderer(heat.reference, extent);
                    destroy_buffer(win.ctx, heat.pixels);
                    heat.pixels = create_buffer(win.ctx, VkDeviceSize(extent.width) * extent.height * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
                    heat.stale = true;
                }
                resize = false;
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
            ImGui::Render();

            if (act.reset_camera) {
                st.scene.camera = st.home;
                moved = true;
            }
            if (!reload.watch.dir.empty() && seconds() >= reload.next_poll) {
                reload.next_poll = seconds() + 0.25;
                if (shaders_changed(reload.watch)) {
                    reload.active = true;
                    act.rebuild = true;
                }
            }
            if (act.rebuild) {
                refresh_variant(reload, st, st.scene.shading);
                if (st.split) refresh_variant(reload, st, st.right);
                // Build the new ones before dropping the old: a failure keeps the last good picture.
                try {
                    Renderer l = build_renderer(win.ctx, st, st.scene.shading, extent, reload);
                    Renderer r;
                    try {
                        if (st.split) r = build_renderer(win.ctx, st, st.right, extent, reload);
                    } catch (...) {
                        destroy_renderer(l);
                        throw;
                    }
                    Edges e;
                    try {
                        e = build_edges(win.ctx, st, l, r);
                    } catch (...) {
                        destroy_renderer(r);
                        destroy_renderer(l);
                        throw;
                    }
                    Heat h;
                    try {
                        h = build_heat(win.ctx, st, extent);
                    } catch (...) {
                        destroy_edges(win.ctx, e);
                        destroy_renderer(r);
                        destroy_renderer(l);
                        throw;
                    }
                    destroy_heat(win.ctx, heat);
                    destroy_edges(win.ctx, edges);
                    destroy_renderer(left);
                    destroy_renderer(right);
                    left = std::move(l);
                    right = std::move(r);
                    edges = e;
                    heat = h;
                    st.triangles = triangle_count(left);
                } catch (const std::exception& e) {
                    st.status = e.what();
                }
                moved = false;  // the new renderers already have the live scene
            }
            if (act.uniforms || moved) {
                sync_uniforms(left, st);
                if (right.ctx) sync_uniforms(right, st);
                if (heat.reference.ctx) sync_uniforms(heat.reference, st);
                heat.stale = true;
            }
            if (heat.reference.ctx && heat.stale) update_heat(heat, left, st);
            if (act.save) {
                try {
                    st.status = save_scene(a.save, st, extent);
                } catch (const std::exception& e) {
                    st.status = e.what();
                }
            }

            ViewFrame f;
            f.left = &left;
            f.right = st.split && right.ctx && !heat.reference.ctx ? &right : nullptr;
            f.picture = heat.reference.ctx ? &heat.pixels : nullptr;
            f.divider = st.divider;
            f.edges_left = edges.left;
            f.edges_right = f.right ? edges.right : VK_NULL_HANDLE;
            f.ui = a.hide_ui ? nullptr : ImGui::GetDrawData();
            // With --screenshot every frame keeps its copy, and the last one presented is written at the
            // end, however the loop ends (--frames, Esc, the window closed, SIGTERM).
            f.screenshot = !a.screenshot.empty() || act.screenshot;
            const FrameStats stats = draw_view_frame(win, f);
            resize = stats.out_of_date;
            if (!stats.presented) continue;
            st.cpu_ms = stats.cpu_ms;
            st.gpu_ms = stats.gpu_ms;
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
            if (frame == 0) throw EnvironmentError("no frame was presented, so there is no screenshot");
            write_png(a.screenshot, screenshot_image(win), Encoding::Linear);
        }
    } catch (...) {
        vkDeviceWaitIdle(win.ctx.device);
        destroy_heat(win.ctx, heat);
        destroy_edges(win.ctx, edges);
        destroy_renderer(right);
        destroy_renderer(left);
        destroy_view_window(win);
        throw;
    }
    vkDeviceWaitIdle(win.ctx.device);
    destroy_heat(win.ctx, heat);
    destroy_edges(win.ctx, edges);
    destroy_renderer(right);
    destroy_renderer(left);
    destroy_view_window(win);
    if (int n = validation_message_count(); n > 0) {
        std::fprintf(stderr, "shadelab: %d validation messages\n", n);
        return 3;
    }
    return 0;
}

} // namespace shadelab
