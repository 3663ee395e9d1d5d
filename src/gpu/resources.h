// Buffers, images and one-off command submission.
#pragma once
#include <functional>
#include <span>

#include <vulkan/vulkan.h>

#include "gpu/context.h"

namespace shadelab {

// A buffer in host-visible, coherent memory, mapped for its whole life: on lavapipe and unified-memory
// GPUs that is the only kind of memory there is, so no staging copy is needed.
struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

// Throws EnvironmentError if no host-visible memory fits. `size` must be > 0.
Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage);
// Creates a buffer holding a copy of `bytes`.
Buffer create_buffer_with(const Context& ctx, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage);
void destroy_buffer(const Context& ctx, Buffer& buffer);

// A 2D image with one view of its whole extent: optimally tiled in device-local memory, or (create_mapped_image)
// linear in host-visible memory, mapped for its whole life, so that the host reads what the device wrote
// where it wrote it.
struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    const void* mapped = nullptr;  // a mapped image's first texel, else null
    VkDeviceSize row_pitch = 0;    // a mapped image's bytes from one row to the next
};

Image create_image(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect);
// Whether the device can render into a linear image of `format` and `extent` with `usage`: not every GPU
// can (lavapipe can, at no cost, as its images are all linear).
bool can_map_image(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage);
// A linear colour image in host-visible, coherent memory (cached where the device has such), mapped.
// Only where can_map_image says so. The host may read it in VK_IMAGE_LAYOUT_GENERAL.
Image create_mapped_image(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage);
void destroy_image(const Context& ctx, Image& image);

// Records `record` into a fresh command buffer, submits it and waits for it to finish.
void immediate_submit(const Context& ctx, const std::function<void(VkCommandBuffer)>& record);

// A descriptor pool that holds one set of `layout` (with `sizes` descriptors), and that set.
void create_single_set(const Context& ctx, std::span<const VkDescriptorPoolSize> sizes, VkDescriptorSetLayout layout,
                       VkDescriptorPool& pool, VkDescriptorSet& set);

// One image's layout change and dependency (mip 0, layer 0), to record alone or with others.
VkImageMemoryBarrier2 image_barrier(VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                                    VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                                    VkAccessFlags2 dst_access);

// A layout transition of a whole colour or depth image, as one synchronization2 barrier.
void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                      VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                      VkAccessFlags2 dst_access);

// A global memory barrier: src_stage's src_access writes made visible to dst_stage's dst_access.
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                    VkAccessFlags2 dst_access);

// Makes the transfers recorded so far (copies into host-visible buffers) visible to the host once
// the submission's fence has signalled.
void transfer_to_host_barrier(VkCommandBuffer cmd);

} // namespace shadelab
