#include "gpu/swapchain.h"

#include <algorithm>

#include "util/error.h"

namespace shadelab {

Swapchain create_swapchain(const Context& ctx, VkSurfaceKHR surface, uint32_t width, uint32_t height,
                           VkSwapchainKHR old) {
    VkBool32 can_present = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical, ctx.queue_family, surface, &can_present));
    if (!can_present) throw EnvironmentError("the Vulkan device's graphics queue cannot present to this window");

    VkSurfaceCapabilitiesKHR caps{};
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physical, surface, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw EnvironmentError("this window's swapchain images cannot be transfer destinations");

    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &count, formats.data()));
    if (formats.empty()) throw EnvironmentError("this window offers no swapchain formats");
    // UNORM, not SRGB: the values shown are the linear intensities, as the default PNG encoding writes them.
    Swapchain s;
    s.format = formats[0];
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
        auto it = std::find_if(formats.begin(), formats.end(), [&](const VkSurfaceFormatKHR& f) { return f.format == wanted; });
        if (it != formats.end()) { s.format = *it; break; }
    }

    if (caps.currentExtent.width != UINT32_MAX) {
        s.extent = caps.currentExtent;
    } else {
        s.extent.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
        s.extent.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    uint32_t images = std::max(2u, caps.minImageCount);
    if (caps.maxImageCount) images = std::min(images, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = images;
    info.imageFormat = s.format.format;
    info.imageColorSpace = s.format.colorSpace;
    info.imageExtent = s.extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    VK_CHECK(vkCreateSwapchainKHR(ctx.device, &info, nullptr, &s.swapchain));

    try {
        VK_CHECK(vkGetSwapchainImagesKHR(ctx.device, s.swapchain, &count, nullptr));
        s.images.resize(count);
        VK_CHECK(vkGetSwapchainImagesKHR(ctx.device, s.swapchain, &count, s.images.data()));
        s.rendered.resize(count, VK_NULL_HANDLE);
        for (VkSemaphore& sem : s.rendered) {
            VkSemaphoreCreateInfo sinfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
            VK_CHECK(vkCreateSemaphore(ctx.device, &sinfo, nullptr, &sem));
        }
    } catch (...) {
        destroy_swapchain(ctx, s);
        throw;
    }
    return s;
}

void destroy_swapchain(const Context& ctx, Swapchain& s) {
    for (VkSemaphore sem : s.rendered)
        if (sem) vkDestroySemaphore(ctx.device, sem, nullptr);
    if (s.swapchain) vkDestroySwapchainKHR(ctx.device, s.swapchain, nullptr);
    s = Swapchain{};
}

} // namespace shadelab
