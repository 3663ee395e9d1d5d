// The offscreen render target and the recording of one frame into it: the one rendering path that
// the headless renderer, the viewer and the comparison tool share.
#pragma once
#include <glm/glm.hpp>

#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "gpu/scene_gpu.h"

namespace shadelab {

// Colour (kColorFormat, float, or kColorFormat8), depth, and optionally the primitive-ID attachment (kIdFormat).
// A mapped target's colour and ID images are linear and mapped (Image::mapped), so that the host reads a
// frame where it was drawn; else they are copied out (record_readback).
struct RenderTarget {
    VkExtent2D extent{};
    Image color;
    Image ids;  // image == VK_NULL_HANDLE without IDs
    Image depth;
    bool mapped() const { return color.mapped != nullptr; }
};

// `mapped` asks for a mapped target, which it is on a CPU device that can render into linear images of
// its formats (can_map_image), and otherwise not. `storage` makes the colour and ID images storage
// images too, which the metrics pass (gpu/metrics_pass.h) reads where they lie.
RenderTarget create_target(const Context& ctx, VkExtent2D extent, bool with_ids, VkFormat color_format = kColorFormat,
                           bool mapped = false, bool storage = false);
void destroy_target(const Context& ctx, RenderTarget& target);

// The layout record_frame leaves the colour and ID images in, and the stage and access it makes their
// writes visible to: TRANSFER_SRC_OPTIMAL for a copy or a blit, or GENERAL for the host in a mapped target.
VkImageLayout frame_layout(const RenderTarget& target);
VkPipelineStageFlags2 frame_next_stage(const RenderTarget& target);
VkAccessFlags2 frame_next_access(const RenderTarget& target);

// Two timestamps and one pipeline-statistics query (vertex and fragment shader invocations) per frame.
struct FrameQueries {
    VkQueryPool timestamps = VK_NULL_HANDLE;
    VkQueryPool statistics = VK_NULL_HANDLE;  // VK_NULL_HANDLE where the device has no statistics queries
};

FrameQueries create_queries(const Context& ctx);
void destroy_queries(const Context& ctx, FrameQueries& queries);

struct FrameResults {
    double gpu_ms = 0;
    uint64_t vertex_invocations = 0;
    uint64_t fragment_invocations = 0;
};
// Reads the queries of the frame last recorded; the frame must have finished.
FrameResults read_queries(const Context& ctx, const FrameQueries& queries);

// Clears the target to `background`, draws every mesh of `scene` with `pipeline`, and leaves the colour
// (and ID) image in TRANSFER_SRC_OPTIMAL, ready to be copied to a buffer or blitted to a swapchain; or,
// in a mapped target, in GENERAL, made visible to the host once the frame's fence has signalled.
// With `queries`, the frame also writes its two timestamps and its statistics there; null leaves them
// out, which on lavapipe is two scenes fewer (record_frame's comment).
void record_frame(VkCommandBuffer cmd, const RenderTarget& target, const GpuScene& scene, const PipelineLayout& layout,
                  VkPipeline pipeline, const glm::vec3& background, const FrameQueries* queries);

// Inside a rendering pass over `extent`, with the pipeline bound (before the rendering began:
// record_frame says why): sets the viewport and scissor to it, binds the scene's descriptor set, and
// draws every mesh of `scene` (per object: front face, and its material and index as push constants).
// record_frame and the viewer's edges share it.
void draw_meshes(VkCommandBuffer cmd, VkExtent2D extent, const GpuScene& scene, const PipelineLayout& layout);

// Copies the colour image (and the ID image, if any) into host-visible buffers sized for them,
// and makes the writes visible to the host. Call after record_frame in the same or a later submission.
void record_readback(VkCommandBuffer cmd, const RenderTarget& target, const Buffer& color, const Buffer* ids);

// Copies the depth image (kDepthFormat: one float a pixel, row after row) into a host-visible buffer of
// width * height * 4 bytes, and makes it visible to the host; after record_frame, which leaves the depth
// image in DEPTH_ATTACHMENT_OPTIMAL (this leaves it in TRANSFER_SRC_OPTIMAL; the next frame clears it).
void record_depth_readback(VkCommandBuffer cmd, const RenderTarget& target, const Buffer& depth);

} // namespace shadelab
