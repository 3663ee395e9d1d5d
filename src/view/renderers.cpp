#include "view/renderers.h"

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
    o.metrics_input = st.heat;  // the heat map reads the variant's frame and the reference's where they lie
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
            r.heat = create_metrics_pass(ctx, extent);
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
    destroy_metrics_pass(ctx, r.heat);
    destroy_renderer(r.reference);
    destroy_renderer(r.right);
    destroy_renderer(r.left);
    r = ViewRenderers{};
}

void resize_view_renderers(const Context& ctx, ViewRenderers& r, VkExtent2D extent) {
    vkDeviceWaitIdle(ctx.device);
    for (Renderer* x : {&r.left, &r.right, &r.reference})
        if (x->ctx) resize_renderer(*x, extent.width, extent.height);
    if (r.heat.layout) resize_metrics_pass(ctx, r.heat, extent);
}

void sync_view_uniforms(ViewRenderers& r, const ViewState& st) {
    for (Renderer* x : {&r.left, &r.right, &r.reference})
        if (x->ctx) sync_uniforms(*x, st);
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
