#include "view/renderers.h"

#include <algorithm>
#include <cstring>

#include "gpu/edges.h"
#include "render/auto_tessellation.h"
#include "view/detail.h"
#include "view/heatmap.h"

namespace shadelab {
namespace {

RenderOptions options_for(const ViewState& st, Shading shading, VkExtent2D extent) {
    RenderOptions o;
    o.width = extent.width;
    o.height = extent.height;
    o.shading = shading;
    o.terms = st.terms;  // the heat map's reference too: like is compared with like
    o.bake_scene = false;  // the camera, lights and materials may change every frame
    o.mapped_target = false;  // blitted to the window, as TRANSFER_SRC_OPTIMAL
    return o;
}

Renderer build_variant(Context& ctx, const ViewState& st, Shading shading, VkExtent2D extent, const ShaderOverrides& shaders) {
    RenderOptions o = options_for(st, shading, extent);
    // A pinned probe draws with the PROBE shaders (not under the heat map, which draws no variant).
    o.probe = st.probe.pinned && !st.heat;
    if (auto it = shaders.find(variant_slot(shading)); it != shaders.end()) {
        o.vert_spirv = o.probe ? it->second.probe_vert : it->second.vert;
        o.frag_spirv = o.probe ? it->second.probe_frag : it->second.frag;
    }
    // "tessellation": "auto" resolves per variant and window size, and "detail": "auto" per window height,
    // exactly as `render` resolves them.
    PrepareOptions prepare;
    prepare.view_height = int(extent.height);
    prepare.chains = object_chains(st);
    return create_renderer(ctx, prepare_scene(resolve_auto_tessellation(st.scene, shading, int(extent.width), int(extent.height)), prepare), o);
}

Buffer heat_buffer(const Context& ctx, VkExtent2D e) {
    return create_buffer(ctx, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
}

void sync_uniforms(Renderer& r, const ViewState& st) {
    r.scene.scene.camera = st.scene.camera;
    r.scene.scene.lights = st.scene.lights;
    r.scene.scene.background = st.scene.background;
    for (size_t i = 0; i < r.scene.objects.size() && i < st.scene.objects.size(); ++i)
        r.scene.objects[i].material = st.scene.objects[i].material;
    update_uniforms(r);
}

} // namespace

int variant_slot(Shading s) { return s == Shading::Flat ? 0 : s == Shading::Gouraud ? 1 : 2; }

ViewRenderers build_view_renderers(Context& ctx, const ViewState& st, VkExtent2D extent, const ShaderOverrides& shaders) {
    ViewRenderers r;
    try {
        r.left = build_variant(ctx, st, st.scene.shading, extent, shaders);
        if (st.split) r.right = build_variant(ctx, st, st.right, extent, shaders);
        if (st.edges && st.edges_supported) {
            r.edges_left = create_edges_pipeline(ctx, r.left.layout, st.scene.shading == Shading::Flat);
            if (r.right.ctx) r.edges_right = create_edges_pipeline(ctx, r.right.layout, st.right == Shading::Flat);
        }
        if (st.heat) {
            PrepareOptions prepare;
            prepare.chains = object_chains(st);  // the authored meshes, not read again
            r.reference = create_renderer(ctx, prepare_scene(heat_reference_scene(st.scene), prepare),
                                          options_for(st, Shading::Phong, extent));
            r.heat_pixels = heat_buffer(ctx, extent);
        }
    } catch (...) {
        destroy_view_renderers(ctx, r);
        throw;
    }
    return r;
}

void destroy_view_renderers(const Context& ctx, ViewRenderers& r) {
    vkDeviceWaitIdle(ctx.device);
    if (r.edges_left) vkDestroyPipeline(ctx.device, r.edges_left, nullptr);
    if (r.edges_right) vkDestroyPipeline(ctx.device, r.edges_right, nullptr);
    destroy_buffer(ctx, r.heat_pixels);
    destroy_renderer(r.reference);
    destroy_renderer(r.right);
    destroy_renderer(r.left);
    r = ViewRenderers{};
}

void resize_view_renderers(const Context& ctx, ViewRenderers& r, VkExtent2D extent) {
    vkDeviceWaitIdle(ctx.device);
    for (Renderer* x : {&r.left, &r.right, &r.reference})
        if (x->ctx) resize_renderer(*x, extent.width, extent.height);  // the heat map reads their readbacks
    if (r.heat_pixels.buffer) {
        destroy_buffer(ctx, r.heat_pixels);
        r.heat_pixels = heat_buffer(ctx, extent);
    }
    r.heat_stale = true;
}

void sync_view_uniforms(ViewRenderers& r, const ViewState& st) {
    for (Renderer* x : {&r.left, &r.right, &r.reference})
        if (x->ctx) sync_uniforms(*x, st);
    r.heat_stale = true;
}

void update_heat_map(ViewRenderers& r, ViewState& st) {
    if (!r.reference.ctx || !r.heat_stale) return;
    render_frames(r.left, 1);
    render_frames(r.reference, 1);
    const ImageF a = read_back(r.left).color;
    const ImageF b = read_back(r.reference).color;
    const std::vector<uint8_t> bytes = encode_rgba8(difference_heatmap(a, b, st.heat_range, st.heat_largest), Encoding::Linear);
    std::memcpy(r.heat_pixels.mapped, bytes.data(), std::min(bytes.size(), size_t(r.heat_pixels.size)));
    r.heat_stale = false;
}

std::vector<DetailChoice> detail_choices(const Renderer& r) {
    std::vector<DetailChoice> out;
    for (const PreparedObject& o : r.scene.objects) out.push_back(o.detail);
    return out;
}

size_t triangle_count(const Renderer& r) {
    size_t n = 0;
    for (const PreparedObject& o : r.scene.objects) n += o.mesh.triangle_count();
    return n;
}

} // namespace shadelab
