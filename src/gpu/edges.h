// The viewer's "show edges" overlay: every triangle's edges drawn as lines over a finished frame,
// depth-tested against the frame's own depth so that hidden edges stay hidden.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/frame.h"

namespace shadelab {

// True if the device can draw polygons as lines (fillModeNonSolid; the context enables it when present).
bool edges_supported(const Context& ctx);

// A line-mode pipeline with the scene's layout; `flat_layout` for the flat variant's 9-float vertices.
// Throws EnvironmentError on failure.
VkPipeline create_edges_pipeline(const Context& ctx, const PipelineLayout& layout, bool flat_layout);

// Draws the edges of `scene` into `target` after record_frame: the colour image goes from and back to
// TRANSFER_SRC_OPTIMAL, the depth image stays in DEPTH_ATTACHMENT_OPTIMAL.
void record_edges(VkCommandBuffer cmd, const RenderTarget& target, const GpuScene& scene, const PipelineLayout& layout,
                  VkPipeline pipeline);

} // namespace shadelab
