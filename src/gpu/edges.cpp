#include "gpu/edges.h"

#include "util/error.h"

namespace shadelab {

bool edges_supported(const Context& ctx) {
    VkPhysicalDeviceFeatures f{};
    vkGetPhysicalDeviceFeatures(ctx.physical, &f);
    return f.fillModeNonSolid;
}

VkPipeline create_edges_pipeline(const Context& ctx, const PipelineLayout& layout, bool flat_layout) {
    // The variants' vertex strides (pipelines.cpp): position, normal, and for flat the centroid.
    VkVertexInputBindingDescription binding{0, uint32_t((flat_layout ? 9 : 6) * sizeof(float)), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription position{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0};
    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex_input.vertexBindingDescriptionCount = 1;
    vertex_input.pVertexBindingDescriptions = &binding;
    vertex_input.vertexAttributeDescriptionCount = 1;
    vertex_input.pVertexAttributeDescriptions = &position;

    PipelineState state;
    state.stages = create_stages(ctx, "edges.vert", "edges.frag");
    state.vertex_input = &vertex_input;
    state.color_formats = std::span(&kColorFormat, 1);
    state.polygon_mode = VK_POLYGON_MODE_LINE;  // culled as the frame was: the edges of the faces drawn
    // Pulled towards the eye, so that a line wins against the face it bounds (they share the depth).
    state.depth_bias_constant = -2.0f;
    state.depth_bias_slope = -1.0f;
    state.depth_write = false;
    state.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    return build_pipeline(ctx, layout, state);
}

void record_edges(VkCommandBuffer cmd, const RenderTarget& target, const GpuScene& scene, const PipelineLayout& layout,
                  VkPipeline pipeline) {
    transition_image(cmd, target.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, 0,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    // The frame's depth writes before these depth reads; the layout stays.
    VkMemoryBarrier2 depth_barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    depth_barrier.srcStageMask = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    depth_barrier.srcAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    depth_barrier.dstStageMask = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    depth_barrier.dstAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &depth_barrier;
    vkCmdPipelineBarrier2(cmd, &dep);

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color.view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, target.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);  // before the rendering, as record_frame does
    vkCmdBeginRendering(cmd, &rendering);
    // The same draws as record_frame's, so each line lies on a triangle that frame drew.
    draw_meshes(cmd, target.extent, scene, layout);
    vkCmdEndRendering(cmd);
    transition_image(cmd, target.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

} // namespace shadelab
