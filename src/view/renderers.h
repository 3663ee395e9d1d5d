// The renderers the viewer draws with, built and rebuilt together from the live ViewState: the
// variant, the split view's second variant, the edges overlay's pipelines and the heat map's reference.
#pragma once
#include <map>

#include "gpu/metrics_pass.h"
#include "render/renderer.h"
#include "view/reload.h"
#include "view/ui.h"

namespace shadelab {

struct ViewRenderers {
    Renderer left;                              // the variant (left of the divider)
    Renderer right;                             // split view only
    VkPipeline edges_left = VK_NULL_HANDLE;     // show edges only: gpu/edges.h, per vertex layout
    VkPipeline edges_right = VK_NULL_HANDLE;
    Renderer reference;                         // heat map only: Phong, fine (view/heatmap.h)
    MetricsPass heat;                           // heat map only: record_heat_map's pass, the window's size
};

// Run-time compiled shaders (hot reload) by variant_slot; a variant without one uses the embedded SPIR-V.
using ShaderOverrides = std::map<int, VariantSpirv>;
// Blinn-Phong shares Phong's shader files, so its slot.
int variant_slot(Shading shading);

// Builds everything the state asks for at `extent`, all or nothing (throws InputError for a bad OBJ,
// EnvironmentError for a pipeline that cannot be made, or a heat map on a device without the metrics
// pass; nothing is left behind).
ViewRenderers build_view_renderers(Context& ctx, const ViewState& st, VkExtent2D extent, const ShaderOverrides& shaders);
void destroy_view_renderers(const Context& ctx, ViewRenderers& r);

// New targets (and the heat map) after the window changed size.
void resize_view_renderers(const Context& ctx, ViewRenderers& r, VkExtent2D extent);
// The live scene's camera, lights, background and materials into every renderer's uniforms.
void sync_view_uniforms(ViewRenderers& r, const ViewState& st);

size_t triangle_count(const Renderer& r);
// Each object's level of detail as `r` draws it.
std::vector<DetailChoice> detail_choices(const Renderer& r);

} // namespace shadelab
