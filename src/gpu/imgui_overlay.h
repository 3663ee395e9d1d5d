// Dear ImGui (1.86, Debian's libimgui-dev) drawn over the viewer's 8-bit composite image.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/resources.h"

struct GLFWwindow;
struct ImDrawData;

namespace shadelab {

// ImGui's Vulkan backend in 1.86 draws inside a VkRenderPass (no dynamic rendering), so the overlay owns
// one: it loads the composite image (the scene already blitted in) and leaves it in TRANSFER_SRC_OPTIMAL
// for the copy to the swapchain and for screenshots.
struct ImguiOverlay {
    VkRenderPass render_pass = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VkExtent2D extent{};
    bool initialised = false;     // ImGui's context and its GLFW backend exist
    bool vulkan_backend = false;  // ImGui_ImplVulkan_Init succeeded
};

// Creates ImGui's context and both backends (GLFW input, Vulkan drawing) and uploads the font.
// `format` is the composite image's format; `image_count` >= 2 is how many frames' buffers ImGui keeps.
ImguiOverlay create_imgui_overlay(const Context& ctx, GLFWwindow* window, VkFormat format, uint32_t image_count);
void destroy_imgui_overlay(const Context& ctx, ImguiOverlay& overlay);

// Points the overlay at a (new) composite image after a resize.
void set_overlay_target(const Context& ctx, ImguiOverlay& overlay, const Image& composite);

// Draws `data` over the composite, which must be in COLOR_ATTACHMENT_OPTIMAL; leaves it in TRANSFER_SRC_OPTIMAL.
void record_imgui_overlay(VkCommandBuffer cmd, const ImguiOverlay& overlay, ImDrawData* data);

} // namespace shadelab
