// The window's swapchain: images that the viewer copies its composited frame into and presents.
#pragma once
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"

namespace shadelab {

// The images are only ever transfer destinations: the viewer draws elsewhere (the offscreen target,
// then an 8-bit composite image) and blits the result in, so no views or framebuffers are needed here.
struct Swapchain {
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format{};
    VkExtent2D extent{};
    std::vector<VkImage> images;
    std::vector<VkSemaphore> rendered;  // one per image: the present waits on the image's own semaphore
};

// Creates a swapchain for `surface` of about width x height (the surface's current extent wins where it
// has one), FIFO, preferring B8G8R8A8_UNORM so that the bytes on screen are round(255 * I), as in
// `shadelab render --encoding linear`. `old` (may be VK_NULL_HANDLE) is handed over for reuse.
// Throws EnvironmentError if the surface cannot be a transfer destination or the queue cannot present.
Swapchain create_swapchain(const Context& ctx, VkSurfaceKHR surface, uint32_t width, uint32_t height,
                           VkSwapchainKHR old = VK_NULL_HANDLE);
void destroy_swapchain(const Context& ctx, Swapchain& swapchain);

} // namespace shadelab
