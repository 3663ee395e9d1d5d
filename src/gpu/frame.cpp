#include "gpu/frame.h"

#include <array>

namespace shadelab {

RenderTarget create_target(const Context& ctx, VkExtent2D extent, bool with_ids, VkFormat color_format, bool mapped, bool storage) {
    RenderTarget t;
    t.extent = extent;
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | (storage ? VK_IMAGE_USAGE_STORAGE_BIT : 0);
    // Only on a CPU device (lavapipe), whose images are all linear in host memory anyway, so that the
    // frame costs the same. A GPU would render into a linear image more slowly, and into host memory
    // across its bus: there the frame is copied out instead, once, when it is read.
    mapped = mapped && ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && can_map_image(ctx, extent, color_format, usage) &&
             (!with_ids || can_map_image(ctx, extent, kIdFormat, usage));
    const auto color_image = [&](VkFormat format) {
        return mapped ? create_mapped_image(ctx, extent, format, usage) : create_image(ctx, extent, format, usage, VK_IMAGE_ASPECT_COLOR_BIT);
    };
    try {
        t.color = color_image(color_format);
        if (with_ids) t.ids = color_image(kIdFormat);
        t.depth = create_image(ctx, extent, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_DEPTH_BIT);
    } catch (...) {
        destroy_target(ctx, t);
        throw;
    }
    return t;
}

void destroy_target(const Context& ctx, RenderTarget& t) {
    destroy_image(ctx, t.color);
    destroy_image(ctx, t.ids);
    destroy_image(ctx, t.depth);
    t = RenderTarget{};
}

VkImageLayout frame_layout(const RenderTarget& t) { return t.mapped() ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL; }
VkPipelineStageFlags2 frame_next_stage(const RenderTarget& t) {
    return t.mapped() ? VK_PIPELINE_STAGE_2_HOST_BIT : VK_PIPELINE_STAGE_2_TRANSFER_BIT;
}
VkAccessFlags2 frame_next_access(const RenderTarget& t) { return t.mapped() ? VK_ACCESS_2_HOST_READ_BIT : VK_ACCESS_2_TRANSFER_READ_BIT; }

FrameQueries create_queries(const Context& ctx) {
    FrameQueries q;
    VkQueryPoolCreateInfo ts{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    ts.queryType = VK_QUERY_TYPE_TIMESTAMP;
    ts.queryCount = 2;
    VK_CHECK(vkCreateQueryPool(ctx.device, &ts, nullptr, &q.timestamps));
    if (ctx.has_statistics) {
        VkQueryPoolCreateInfo st{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        st.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
        st.queryCount = 1;
        st.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT |
                                VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
        VK_CHECK(vkCreateQueryPool(ctx.device, &st, nullptr, &q.statistics));
    }
    return q;
}

void destroy_queries(const Context& ctx, FrameQueries& q) {
    if (q.timestamps) vkDestroyQueryPool(ctx.device, q.timestamps, nullptr);
    if (q.statistics) vkDestroyQueryPool(ctx.device, q.statistics, nullptr);
    q = FrameQueries{};
}

FrameResults read_queries(const Context& ctx, const FrameQueries& q) {
    FrameResults r;
    std::array<uint64_t, 2> ts{};
    VK_CHECK(vkGetQueryPoolResults(ctx.device, q.timestamps, 0, 2, sizeof(ts), ts.data(), sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    r.gpu_ms = double(ts[1] - ts[0]) * double(ctx.properties.limits.timestampPeriod) * 1e-6;
    if (q.statistics) {
        std::array<uint64_t, 2> st{};  // in the order of the bits: vertex, then fragment
        VK_CHECK(vkGetQueryPoolResults(ctx.device, q.statistics, 0, 1, sizeof(st), st.data(), sizeof(st),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        r.vertex_invocations = st[0];
        r.fragment_invocations = st[1];
    }
    return r;
}

void draw_meshes(VkCommandBuffer cmd, VkExtent2D extent, const GpuScene& scene, const PipelineLayout& layout) {
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout.layout, 0, 1, &scene.set, 0, nullptr);
    uint32_t bound = UINT32_MAX;  // the block whose buffers are bound
    for (const GpuMesh& m : scene.meshes) {
        if (m.count == 0) continue;
        if (m.block != bound) {
            const MeshBlock& block = scene.blocks[m.block];
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &block.vertices.buffer, &offset);
            vkCmdBindIndexBuffer(cmd, block.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
            bound = m.block;
        }
        // A mirrored model matrix reverses the on-screen winding of outward faces.
        vkCmdSetFrontFace(cmd, m.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
        vkCmdPushConstants(cmd, layout.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, kDrawDataSize, &m.draw);
        vkCmdDrawIndexed(cmd, m.count, 1, m.first, m.base_vertex, 0);
    }
}

void record_frame(VkCommandBuffer cmd, const RenderTarget& target, const GpuScene& scene, const PipelineLayout& layout,
                  VkPipeline pipeline, const glm::vec3& background, const FrameQueries* queries) {
    const VkQueryPool statistics = queries ? queries->statistics : VK_NULL_HANDLE;
    if (queries) {
        vkCmdResetQueryPool(cmd, queries->timestamps, 0, 2);
        if (statistics) vkCmdResetQueryPool(cmd, statistics, 0, 1);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries->timestamps, 0);
    }

    const bool with_ids = target.ids.image != VK_NULL_HANDLE;
    // The previous contents are cleared, so the old layout is UNDEFINED every frame.
    transition_image(cmd, target.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    if (with_ids)
        transition_image(cmd, target.ids.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    transition_image(cmd, target.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

    std::array<VkRenderingAttachmentInfo, 2> colors{};
    colors[0] = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colors[0].imageView = target.color.view;
    colors[0].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colors[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colors[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colors[0].clearValue.color = {{background.r, background.g, background.b, 1.0f}};
    colors[1] = colors[0];
    colors[1].imageView = target.ids.view;
    colors[1].clearValue.color = VkClearColorValue{};
    colors[1].clearValue.color.uint32[0] = 0;  // object 0: background
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;  // the viewer's edges overlay tests against it
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, target.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = with_ids ? 2 : 1;
    rendering.pColorAttachments = colors.data();
    rendering.pDepthAttachment = &depth;

    // The order below is valid for any driver and chosen for lavapipe 22.3, which bins commands into
    // tiles on its queue thread and hands each flushed "scene" to its two rasteriser threads. It
    // flushes when the framebuffer changes, and the framebuffer takes its sample count from the
    // pipeline bound: bound inside the rendering, the pipeline made the clear a scene of its own,
    // rasterised apart from the draw; bound before, the clear is binned into each tile ahead of its
    // triangles. The statistics query begins inside the rendering so as not to be a scene of its own,
    // and the end timestamp precedes the layout transitions, because lavapipe waits for its
    // rasterisers at a barrier unless it is a command buffer's first or last command or follows
    // another. The first transition above is such a wait, and keeps the start timestamp ahead of the
    // geometry. By lavapipe's source, a frame went from five scenes to three (the README's levers),
    // and without the queries it is one.
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBeginRendering(cmd, &rendering);
    if (statistics) vkCmdBeginQuery(cmd, statistics, 0, 0);
    draw_meshes(cmd, target.extent, scene, layout);
    if (statistics) vkCmdEndQuery(cmd, statistics, 0);
    vkCmdEndRendering(cmd);
    if (queries) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, queries->timestamps, 1);

    const VkImageLayout final_layout = frame_layout(target);
    const VkPipelineStageFlags2 next_stage = frame_next_stage(target);
    const VkAccessFlags2 next_access = frame_next_access(target);
    transition_image(cmd, target.color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, final_layout,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, next_stage, next_access);
    if (with_ids)
        transition_image(cmd, target.ids.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, final_layout,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, next_stage, next_access);
    if (scene.probe.buffer) {
        // The lighting probe's record, written by the PROBE shaders, is the host's to read after the fence.
        memory_barrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    }
}

void record_readback(VkCommandBuffer cmd, const RenderTarget& target, const Buffer& color, const Buffer* ids) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {target.extent.width, target.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, target.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, color.buffer, 1, &region);
    if (ids && target.ids.image)
        vkCmdCopyImageToBuffer(cmd, target.ids.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, ids->buffer, 1, &region);
    transfer_to_host_barrier(cmd);
}

void record_depth_readback(VkCommandBuffer cmd, const RenderTarget& target, const Buffer& depth) {
    transition_image(cmd, target.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    region.imageExtent = {target.extent.width, target.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, target.depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depth.buffer, 1, &region);
    transfer_to_host_barrier(cmd);
}

} // namespace shadelab
